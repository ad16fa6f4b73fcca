#include "link_handshake.hpp"

namespace auv::link {
namespace {

bool is_handshake_address(std::string_view address) {
  return address == kHelloAddress || address == kHelloAnswerAddress;
}

std::string link_key_refusal(Authenticator& auth, std::string_view signed_part, std::string_view tag_hex) {
  if (auth.verify(signed_part, tag_hex)) return "";
  return "the tag is not the HMAC-SHA256 of the handshake sentence under this link's key";
}

}  // namespace

std::string nonce_prefix(const Nonce& n) { return to_hex(n).substr(0, 8) + "..."; }

struct BridgeHandshake::Candidate {
  Nonce vehicle_nonce;
  LinkKey key;
  Authenticator auth;
  Candidate(const LinkKey& link_key, const Nonce& nv, const Nonce& nb)
      : vehicle_nonce(nv), key(link::session_key(link_key, nv, nb)), auth(key) {}
};

BridgeHandshake::BridgeHandshake(const LinkKey& key, const Nonce& bridge_nonce)
    : key_(key), bridge_nonce_(bridge_nonce), link_auth_(key) {}

BridgeHandshake::~BridgeHandshake() = default;

HelloOutcome BridgeHandshake::on_hello(const HelloSentence& h) {
  ++hellos_;
  HelloOutcome out;
  out.vehicle_nonce = h.vehicle_nonce;
  const HelloAnswerSentence answer{h.vehicle_nonce, bridge_nonce_};
  if (session_) {
    if (session_->vehicle_nonce == h.vehicle_nonce) {
      out.kind = HelloKind::kRepeat;
      out.answer = answer;
    } else {
      out.kind = HelloKind::kForeign;
      ++foreign_hellos_;
    }
    return out;
  }
  for (auto it = candidates_.begin(); it != candidates_.end(); ++it)
    if ((*it)->vehicle_nonce == h.vehicle_nonce) {
      // The newest again: replayed hellos of other runs push out the oldest, not one still said.
      auto c = std::move(*it);
      candidates_.erase(it);
      candidates_.push_back(std::move(c));
      out.kind = HelloKind::kRepeat;
      out.answer = answer;
      return out;
    }
  if (candidates_.size() >= kMaxCandidates) candidates_.pop_front();
  candidates_.push_back(std::make_unique<Candidate>(key_, h.vehicle_nonce, bridge_nonce_));
  out.kind = HelloKind::kNew;
  out.answer = answer;
  return out;
}

std::string BridgeHandshake::refusal(std::string_view address, std::string_view signed_part, std::string_view tag_hex) {
  if (is_handshake_address(address)) return link_key_refusal(link_auth_, signed_part, tag_hex);
  if (session_) {
    if (session_->auth.verify(signed_part, tag_hex)) return "";
    return "the tag is not the HMAC-SHA256 of the sentence under this run's session key (a sentence of another "
           "run, or tagged under the link's key)";
  }
  for (auto it = candidates_.begin(); it != candidates_.end(); ++it)
    if ((*it)->auth.verify(signed_part, tag_hex)) {
      session_ = std::move(*it);
      candidates_.clear();
      return "";
    }
  return candidates_.empty() ? "a tick sentence before any hello ($PAUVH): no session key yet"
                             : "the tag is not the HMAC-SHA256 of the sentence under the session key of any hello "
                               "answered (a sentence of another run, or tagged under the link's key)";
}

std::optional<Nonce> BridgeHandshake::vehicle_nonce() const {
  if (!session_) return std::nullopt;
  return session_->vehicle_nonce;
}

std::optional<LinkKey> BridgeHandshake::session_key() const {
  if (!session_) return std::nullopt;
  return session_->key;
}

VehicleHandshake::VehicleHandshake(const LinkKey& key, const Nonce& vehicle_nonce)
    : key_(key), vehicle_nonce_(vehicle_nonce), link_auth_(key) {}

VehicleHandshake::~VehicleHandshake() = default;

AnswerKind VehicleHandshake::on_answer(const HelloAnswerSentence& a) {
  if (a.vehicle_nonce != vehicle_nonce_ || (bridge_nonce_ && *bridge_nonce_ != a.bridge_nonce)) {
    ++foreign_answers_;
    return AnswerKind::kForeign;
  }
  if (session_) return AnswerKind::kRepeat;
  bridge_nonce_ = a.bridge_nonce;
  session_ = std::make_unique<Authenticator>(link::session_key(key_, vehicle_nonce_, a.bridge_nonce));
  return AnswerKind::kEstablished;
}

std::string VehicleHandshake::refusal(std::string_view address, std::string_view signed_part,
                                      std::string_view tag_hex) {
  if (is_handshake_address(address)) return link_key_refusal(link_auth_, signed_part, tag_hex);
  if (!session_) return "a tick sentence before the bridge answered the hello: no session key yet";
  if (session_->verify(signed_part, tag_hex)) return "";
  return "the tag is not the HMAC-SHA256 of the sentence under this run's session key (a sentence of another run, "
         "or tagged under the link's key)";
}

}  // namespace auv::link

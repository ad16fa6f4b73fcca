// The handshake of a link with a key (docs/vehicle-protocol.md, "Authentication"): each end draws
// a nonce at start, the vehicle says hello ($PAUVH, its nonce) until the bridge answers ($PAUVA,
// both nonces), and from then on every tick sentence is tagged under the session key made of the
// two nonces, so a sentence recorded in another run (either direction) carries another session's
// tag and is refused. One state machine per end, each the tag verifier of its end's reader. No
// I/O, no clock: the nonces come in as arguments.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "link_auth.hpp"
#include "vehicle_protocol.hpp"

namespace auv::link {

// What a hello was to the bridge.
enum class HelloKind {
  kNew,      // a nonce not heard before, before the session is settled: answered
  kRepeat,   // the nonce already answered (the answer was lost): answered again, with the same bridge nonce
  kForeign,  // another nonce once the session is settled (a recording of another run): not answered
};
struct HelloOutcome {
  HelloKind kind = HelloKind::kNew;
  Nonce vehicle_nonce{};
  std::optional<HelloAnswerSentence> answer;  // to send, tagged under the link's key
};

// The bridge's end. Its nonce is one per run: every hello before the session is settled is answered
// with it, and the session is the one whose key the first tick sentence is tagged with (so a hello
// replayed from another run, even before the vehicle's own, cannot take the session: nobody without
// the key can tag a tick sentence under it). Once settled, a hello with another nonce is foreign.
class BridgeHandshake final : public TagVerifier {
 public:
  static constexpr std::size_t kMaxCandidates = 8;  // hellos answered before the session is settled
  BridgeHandshake(const LinkKey& key, const Nonce& bridge_nonce);
  ~BridgeHandshake() override;

  HelloOutcome on_hello(const HelloSentence& h);
  // The handshake's sentences under the link's key; tick sentences under the session's key (before
  // it is settled: under a candidate's, which settles it).
  std::string refusal(std::string_view address, std::string_view signed_part, std::string_view tag_hex) override;

  bool established() const { return session_ != nullptr; }
  const Nonce& bridge_nonce() const { return bridge_nonce_; }
  std::optional<Nonce> vehicle_nonce() const;  // the session's, once settled
  std::optional<LinkKey> session_key() const;  // once settled
  std::uint64_t hellos() const { return hellos_; }
  std::uint64_t foreign_hellos() const { return foreign_hellos_; }

 private:
  struct Candidate;
  LinkKey key_;
  Nonce bridge_nonce_;
  Authenticator link_auth_;
  std::deque<std::unique_ptr<Candidate>> candidates_;  // newest last
  std::unique_ptr<Candidate> session_;
  std::uint64_t hellos_ = 0, foreign_hellos_ = 0;
};

// What an answer was to the vehicle.
enum class AnswerKind {
  kEstablished,  // the answer to this run's hello: the session starts
  kRepeat,       // the same answer again (the bridge answered a repeated hello)
  kForeign,      // the answer to another nonce (a recording of another run), or another bridge nonce
                 // once the session runs: ignored
};

// The vehicle's end: its hello, and the session once the bridge answered it.
class VehicleHandshake final : public TagVerifier {
 public:
  VehicleHandshake(const LinkKey& key, const Nonce& vehicle_nonce);
  ~VehicleHandshake() override;

  HelloSentence hello() const { return HelloSentence{vehicle_nonce_}; }
  AnswerKind on_answer(const HelloAnswerSentence& a);
  std::string refusal(std::string_view address, std::string_view signed_part, std::string_view tag_hex) override;

  bool established() const { return session_ != nullptr; }
  Authenticator& link_auth() { return link_auth_; }         // tags the hello
  Authenticator* session_auth() { return session_.get(); }  // tags the tick sentences; null before
  const Nonce& vehicle_nonce() const { return vehicle_nonce_; }
  std::optional<Nonce> bridge_nonce() const { return bridge_nonce_; }
  std::uint64_t foreign_answers() const { return foreign_answers_; }

 private:
  LinkKey key_;
  Nonce vehicle_nonce_;
  Authenticator link_auth_;
  std::optional<Nonce> bridge_nonce_;
  std::unique_ptr<Authenticator> session_;
  std::uint64_t foreign_answers_ = 0;
};

// The first hex digits of a nonce, for logs ("1F2E3D4C...").
std::string nonce_prefix(const Nonce& n);

}  // namespace auv::link

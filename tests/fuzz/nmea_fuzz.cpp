// libFuzzer target of the vehicle link's input path: the line assembler and the sentence parser,
// fed arbitrary bytes, untagged and (with the test key of docs/vehicle-protocol.md) tagged.
// Invariants checked on top of "no crash, no sanitizer report": an accepted sentence re-encodes to a
// line that parses back to the same encoding; with a key, nothing untagged is ever accepted and an
// accepted line re-encodes, tagged, to itself; every error is a known class. Through the bridge's end
// of the handshake (the test vector's hello answered) only tagged lines are accepted either.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "line_assembler.hpp"
#include "link_auth.hpp"
#include "link_handshake.hpp"
#include "vehicle_protocol.hpp"

namespace {

const auv::link::LinkKey& test_key() {
  static const auv::link::LinkKey k =
      auv::link::LinkKey::from_hex("000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f");
  return k;
}

auv::link::Authenticator& auth() {
  static auv::link::Authenticator a(test_key());
  return a;
}

// The bridge's end with the hello of docs/vehicle-protocol.md's test vector answered: its session
// key tags the tick sentences it accepts (one state across inputs, as a bridge's over a run).
auv::link::BridgeHandshake& handshake() {
  static auv::link::BridgeHandshake h(test_key(), *auv::link::nonce_from_hex("FFEEDDCCBBAA99887766554433221100"));
  static const bool answered =
      (h.on_hello(auv::link::HelloSentence{*auv::link::nonce_from_hex("00112233445566778899AABBCCDDEEFF")}), true);
  (void)answered;
  return h;
}

void check_error(const auv::link::ParseResult& r) {
  if (!r.ok() && static_cast<std::size_t>(r.error) >= auv::link::kParseErrorCount) std::abort();
}

void check(const auv::link::ParseResult& r) {
  check_error(r);
  if (!r.ok()) return;
  const std::string again = auv::link::encode(*r.sentence);
  const auv::link::ParseResult back = auv::link::parse_sentence(again.substr(0, again.size() - 2), 512);
  if (!back.ok() || auv::link::encode(*back.sentence) != again) std::abort();
  // Tagged under the key, it must pass with the key and give the same sentence back.
  const std::string tagged = auv::link::encode(*r.sentence, &auth());
  const auv::link::ParseResult signed_back =
      auv::link::parse_sentence(tagged.substr(0, tagged.size() - 2), 512, &auth());
  if (!signed_back.ok() || !signed_back.tagged || auv::link::encode(*signed_back.sentence, &auth()) != tagged)
    std::abort();
}

// With the key: accepted only when tagged, and then the line is exactly what the encoder makes.
void check_keyed(const auv::link::ParseResult& r) {
  check_error(r);
  if (!r.ok()) return;
  if (!r.tagged) std::abort();
  const std::string again = auv::link::encode(*r.sentence, &auth());
  // Reals may be written differently ("1.50" vs "1.5"), so compare what the sentence encodes to.
  const auv::link::ParseResult back = auv::link::parse_sentence(again.substr(0, again.size() - 2), 512, &auth());
  if (!back.ok() || auv::link::encode(*back.sentence, &auth()) != again) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // The whole input as one line, as a parser called directly sees it: without and with the key.
  check(auv::link::parse_sentence(bytes, 512));
  check_keyed(auv::link::parse_sentence(bytes, 512, &auth()));
  // The input as a stream, cut in two chunks and as a datagram, through the assembler.
  auv::link::SentenceReader stream(512);
  auv::link::SentenceReader keyed(512, &test_key());
  auv::link::SentenceReader handshaken(512, handshake());
  const std::size_t cut = size == 0 ? 0 : data[0] % (size + 1);
  for (const auto& part : {std::pair{bytes.substr(0, cut), false}, std::pair{bytes.substr(cut), true}}) {
    for (const auto& r : stream.feed(part.first, part.second))
      if (r.sentence) check(auv::link::ParseResult{r.sentence, r.error, r.detail, r.tagged});
    for (const auto& r : keyed.feed(part.first, part.second)) {
      check_keyed(auv::link::ParseResult{r.sentence, r.error, r.detail, r.tagged});
    }
    for (const auto& r : handshaken.feed(part.first, part.second)) {
      check_error(auv::link::ParseResult{r.sentence, r.error, r.detail, r.tagged});
      if (r.sentence && !r.tagged) std::abort();
      if (r.sentence)
        if (const auto* h = std::get_if<auv::link::HelloSentence>(&*r.sentence)) handshake().on_hello(*h);
    }
  }
  return 0;
}

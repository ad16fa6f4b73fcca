// libFuzzer target of the vehicle link's input path: the line assembler and the sentence parser,
// fed arbitrary bytes. Invariants checked on top of "no crash, no sanitizer report": an accepted
// sentence re-encodes to a line that parses back to the same encoding, and every error is a known class.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "line_assembler.hpp"
#include "vehicle_protocol.hpp"

namespace {

void check(const auv::link::ParseResult& r) {
  if (!r.ok()) {
    if (static_cast<std::size_t>(r.error) >= auv::link::kParseErrorCount) std::abort();
    return;
  }
  const std::string again = auv::link::encode(*r.sentence);
  const auv::link::ParseResult back = auv::link::parse_sentence(again.substr(0, again.size() - 2), 512);
  if (!back.ok() || auv::link::encode(*back.sentence) != again) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // The whole input as one line, as a parser called directly sees it.
  check(auv::link::parse_sentence(bytes, 512));
  // The input as a stream, cut in two chunks and as a datagram, through the assembler.
  auv::link::SentenceReader stream(512);
  const std::size_t cut = size == 0 ? 0 : data[0] % (size + 1);
  for (const auto& r : stream.feed(bytes.substr(0, cut), false))
    if (r.sentence) check(auv::link::ParseResult{r.sentence, r.error, r.detail});
  for (const auto& r : stream.feed(bytes.substr(cut), true))
    if (r.sentence) check(auv::link::ParseResult{r.sentence, r.error, r.detail});
  return 0;
}

// The vehicle link protocol of auv_bridge (docs/vehicle-protocol.md): NMEA 0183 framed sentences,
// one table of fields for the parser, the encoder and the documentation. Text in, typed values out:
// no I/O, no DDS, no clock.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "link_auth.hpp"

namespace auv::link {

// Why a line from the link was dropped. Every class is counted separately.
enum class ParseError {
  kTooLong,          // longer than the maximum line length
  kTruncated,        // cut short: no "*hh" checksum trailer, or the line stopped before its terminator
  kBadFraming,       // does not start with '$', or holds a byte outside printable ASCII, or text after "*hh"
  kBadChecksum,      // "hh" is not two hex digits equal to the XOR of the characters between '$' and '*'
  kUnknownSentence,  // the address field names no sentence of this protocol
  kMissingField,     // fewer fields than the sentence has, or an empty (null) field
  kExtraField,       // more fields than the sentence has
  kNotANumber,       // a field that is not a decimal number (or not an integer where one is required)
  kNonFinite,        // a field that is NaN or infinite, or overflows a double
  kOutOfRange,       // a finite value outside its documented range
  kUnauthenticated,  // the link has a key and the sentence carries no tag
  kBadTag,           // a tag that is not 64 hex digits, or (with a key) not the sentence's HMAC-SHA256
};
constexpr std::size_t kParseErrorCount = 12;
const char* to_string(ParseError e);  // snake_case, as in the logs and the exit summary

// One sentence per tick from the vehicle: where it is and how it moves. Radians and SI units.
struct NavSentence {
  std::uint64_t seq = 0;  // tick k of the vehicle
  double stamp_s = 0;     // [s] mission time of the tick, k * T
  double x_m = 0, y_m = 0;
  double psi_rad = 0, u_mps = 0, v_mps = 0, r_radps = 0, p_radps = 0, phi_rad = 0;
  double rudder_rad = 0;     // actual deflection
  std::uint32_t status = 0;  // the vehicle's own STATUS_* bits (failsafe of its watchdog, saturated, rate limited)
};

// One sentence per tick from the vehicle: the latest sonar echo of the cable.
struct ContactSentence {
  std::uint64_t seq = 0;
  double stamp_s = 0;
  double x_m = 0, y_m = 0;
  bool valid = false;
  double range_m = 0, bearing_rad = 0;
};

// One sentence per tick from the bridge: the rudder the vehicle is to hold over its tick seq.
struct DemandSentence {
  std::uint64_t seq = 0;
  double stamp_s = 0;
  double delta_rad = 0;
  bool failsafe = false;  // the bridge had no valid command in time: delta is its failsafe decision
};

// The handshake of a link with a key (docs/vehicle-protocol.md, "Authentication"), before tick 0:
// the vehicle's hello with its nonce of this run, repeated until the bridge answers with both
// nonces. Both are tagged under the link's key; every tick sentence under the session key made of
// the two nonces (session_key in link_auth.hpp).
struct HelloSentence {
  Nonce vehicle_nonce{};
};
struct HelloAnswerSentence {
  Nonce vehicle_nonce{};  // the hello's
  Nonce bridge_nonce{};   // the bridge's of this run
};

using Sentence = std::variant<NavSentence, ContactSentence, DemandSentence, HelloSentence, HelloAnswerSentence>;
// The tick sentences ($PAUVN, $PAUVS, $PAUVR) carry a seq; the handshake's do not.
bool is_tick_sentence(const Sentence& s);
std::uint64_t tick_seq(const Sentence& s);  // the seq of a tick sentence; 0 for the handshake's
// The addresses of the handshake's sentences.
constexpr const char* kHelloAddress = "PAUVH";
constexpr const char* kHelloAnswerAddress = "PAUVA";

// The field table that the parser, the encoder and --interface share.
enum class FieldKind {
  kCount,  // unsigned decimal integer, no sign
  kReal,   // decimal number, finite, within [min, max]
  kFlag,   // 0 or 1
  kBits,   // unsigned decimal integer; only the bits of the mask max may be set
  kHex,    // exactly max hex digits, either case (a nonce)
};
struct FieldSpec {
  const char* name;
  const char* unit;
  FieldKind kind;
  double min, max;
  const char* meaning;
};
struct SentenceSpec {
  const char* address;    // "PAUVN": the text between '$' and the first ','
  const char* direction;  // "vehicle -> bridge"
  const char* summary;
  std::vector<FieldSpec> fields;
};
// $PAUVN, $PAUVS, $PAUVR (a tick, in wire order), then the handshake's $PAUVH, $PAUVA.
const std::vector<SentenceSpec>& sentence_specs();
// The tables as text (for --interface).
std::string describe_sentences();

// The longest line a valid sentence can take (no terminator): the least max_line_length that works.
// Tagged: with "*" and the 64 hex digits of its tag.
std::size_t longest_valid_sentence(bool tagged = false);

struct ParseResult {
  std::optional<Sentence> sentence;            // set on success
  ParseError error = ParseError::kBadFraming;  // meaningful when sentence is empty
  std::string detail;                          // which field and why, for the log
  bool tagged = false;                         // the line carried a tag (checked only when a key was given)
  bool ok() const { return sentence.has_value(); }
};

// Parses one line without its CR LF terminator: "$<body>*hh" or, tagged, "$<body>*hh*<64 hex>".
// With auth (the link's key), the tag must be there and be the HMAC-SHA256 of "$<body>*hh", checked
// before any field is read; without, a tag's format is checked and its value is not. Never throws
// on input; anything but a complete, correct sentence of the table is an error value.
ParseResult parse_sentence(std::string_view line, std::size_t max_length, Authenticator* auth = nullptr);

// Which key the tag of a sentence must be made with, by its address: a link with a handshake tags
// the handshake under the link's key and the tick sentences under the session's (link_handshake.hpp).
class TagVerifier {
 public:
  virtual ~TagVerifier() = default;
  // "" when tag_hex (64 hex digits) is the tag of signed_part ("$<body>*hh") for a sentence of this
  // address (the text between '$' and the first ','); else why not, for the log.
  virtual std::string refusal(std::string_view address, std::string_view signed_part, std::string_view tag_hex) = 0;
};
// As above, the tag checked by the verifier (which a line without a tag never reaches: unauthenticated).
ParseResult parse_sentence(std::string_view line, std::size_t max_length, TagVerifier& verifier);

// "$<address>,<fields>*HH\r\n" with every real as %.17g, so a double survives the round trip bit for
// bit; with auth, tagged: "$<address>,<fields>*HH*<tag>\r\n".
std::string encode(const Sentence& s, Authenticator* auth = nullptr);

// XOR of the bytes between '$' and '*' (the NMEA 0183 checksum).
std::uint8_t nmea_checksum(std::string_view body);

// Per-class counts of dropped lines.
struct ErrorCounts {
  std::array<std::uint64_t, kParseErrorCount> by_class{};
  void add(ParseError e) { ++by_class[static_cast<std::size_t>(e)]; }
  std::uint64_t operator[](ParseError e) const { return by_class[static_cast<std::size_t>(e)]; }
  std::uint64_t total() const;
  std::string summary() const;  // "bad_checksum 2, truncated 1" or "none"
};

}  // namespace auv::link

#include "vehicle_protocol.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "link_auth.hpp"

namespace auv::link {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxPosition_m = 1e7;   // a mission far larger than any survey area
constexpr double kMaxSpeed_mps = 20.0;   // well above any AUV
constexpr double kMaxRate_radps = 10.0;  // the MPC rejects |r| >= 10 rad/s too
constexpr double kMaxStamp_s = 1e9;      // about 31 years of mission time
constexpr double kMaxRange_m = 1e8;
constexpr double kMaxDemand_rad = kPi / 2;  // 90 deg, the limit of auv_plant's accept()
// Vehicle status bits a vehicle may set itself (STATUS_FAILSAFE_RUDDER | SATURATED | RATE_LIMITED);
// STATUS_HARDWARE and STATUS_LINK_LOST are the bridge's.
constexpr double kVehicleStatusMask = 7;
constexpr double kMaxSeq = 18446744073709551615.0;

const std::vector<SentenceSpec> kSpecs = {
    {"PAUVN",
     "vehicle -> bridge",
     "navigation: the vehicle state of tick seq",
     {{"seq", "-", FieldKind::kCount, 0, kMaxSeq, "tick k of the vehicle"},
      {"stamp", "s", FieldKind::kReal, 0, kMaxStamp_s, "mission time of the tick, k*T"},
      {"x", "m", FieldKind::kReal, -kMaxPosition_m, kMaxPosition_m, "north position, earth frame"},
      {"y", "m", FieldKind::kReal, -kMaxPosition_m, kMaxPosition_m, "east position"},
      {"psi", "rad", FieldKind::kReal, -kPi, kPi, "heading, clockwise from north"},
      {"u", "m/s", FieldKind::kReal, -kMaxSpeed_mps, kMaxSpeed_mps, "surge speed through the water"},
      {"v", "m/s", FieldKind::kReal, -kMaxSpeed_mps, kMaxSpeed_mps, "sway speed (starboard positive)"},
      {"r", "rad/s", FieldKind::kReal, -kMaxRate_radps, kMaxRate_radps, "yaw rate"},
      {"p", "rad/s", FieldKind::kReal, -kMaxRate_radps, kMaxRate_radps, "roll rate"},
      {"phi", "rad", FieldKind::kReal, -kPi, kPi, "roll angle"},
      {"rudder", "rad", FieldKind::kReal, -kMaxDemand_rad, kMaxDemand_rad, "actual rudder (positive turns to port)"},
      {"status", "bits", FieldKind::kBits, 0, kVehicleStatusMask,
       "1 vehicle watchdog failsafe, 2 rudder saturated, 4 rudder rate limited"}}},
    {"PAUVS",
     "vehicle -> bridge",
     "sonar contact: the latest echo of the cable at tick seq",
     {{"seq", "-", FieldKind::kCount, 0, kMaxSeq, "tick k of the vehicle"},
      {"stamp", "s", FieldKind::kReal, 0, kMaxStamp_s, "mission time of the tick"},
      {"x", "m", FieldKind::kReal, -kMaxPosition_m, kMaxPosition_m, "north position of the echo"},
      {"y", "m", FieldKind::kReal, -kMaxPosition_m, kMaxPosition_m, "east position of the echo"},
      {"valid", "0/1", FieldKind::kFlag, 0, 1, "0: no echo this tick, x and y are the last one"},
      {"range", "m", FieldKind::kReal, 0, kMaxRange_m, "distance vehicle to echo"},
      {"bearing", "rad", FieldKind::kReal, -kPi, kPi, "direction of the echo, earth frame"}}},
    {"PAUVR",
     "bridge -> vehicle",
     "rudder demand: the rudder to hold over tick seq",
     {{"seq", "-", FieldKind::kCount, 0, kMaxSeq, "the tick it answers (seq of the PAUVN)"},
      {"stamp", "s", FieldKind::kReal, 0, kMaxStamp_s, "mission time of that tick"},
      {"delta", "rad", FieldKind::kReal, -kMaxDemand_rad, kMaxDemand_rad, "demanded rudder (positive turns to port)"},
      {"failsafe", "0/1", FieldKind::kFlag, 0, 1, "1: no valid command in time, delta is the failsafe decision"}}},
    {"PAUVH",
     "vehicle -> bridge",
     "hello (a link with a key, before tick 0): the vehicle's nonce of this run, until answered",
     {{"vehicle_nonce", "hex", FieldKind::kHex, kNonceHexDigits, kNonceHexDigits,
       "16 random bytes drawn at start, 32 hex digits"}}},
    {"PAUVA",
     "bridge -> vehicle",
     "hello answer: both nonces; tick sentences are then tagged under the session key",
     {{"vehicle_nonce", "hex", FieldKind::kHex, kNonceHexDigits, kNonceHexDigits, "the hello's nonce"},
      {"bridge_nonce", "hex", FieldKind::kHex, kNonceHexDigits, kNonceHexDigits,
       "16 random bytes the bridge drew at start"}}},
};

// One parsed field: integers exactly, reals as doubles.
struct Value {
  std::uint64_t count = 0;
  double real = 0;
  Nonce nonce{};
};

bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

// NaN and infinity spelt out, as printf or a sloppy sender writes them.
bool names_non_finite(std::string_view t) {
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.remove_prefix(1);
  return iequals(t, "nan") || iequals(t, "inf") || iequals(t, "infinity");
}

// Decimal syntax only: [+-] digits [. digits] [e [+-] digits]. No hex, no spaces, no "nan".
bool decimal_syntax(std::string_view t) {
  std::size_t i = 0, n = t.size();
  if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < n && is_digit(t[i])) ++i, ++digits;
  if (i < n && t[i] == '.') {
    ++i;
    while (i < n && is_digit(t[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
    std::size_t exp_digits = 0;
    while (i < n && is_digit(t[i])) ++i, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return i == n;
}

std::string field_label(const FieldSpec& f, std::size_t index) {
  return "field " + std::to_string(index + 1) + " (" + f.name + ")";
}

ParseResult failure(ParseError e, std::string detail) {
  ParseResult r;
  r.error = e;
  r.detail = std::move(detail);
  return r;
}

std::string shown(std::string_view t) {
  constexpr std::size_t kShow = 24;
  std::string s(t.substr(0, kShow));
  if (t.size() > kShow) s += "...";
  return "'" + s + "'";
}

// Parses one field by its spec; returns an error result (ok() false, detail set) or nullopt on success.
std::optional<ParseResult> parse_field(const FieldSpec& f, std::size_t index, std::string_view t, Value& out) {
  const std::string at = field_label(f, index);
  if (t.empty()) return failure(ParseError::kMissingField, at + " is empty");
  if (f.kind == FieldKind::kReal) {
    if (names_non_finite(t)) return failure(ParseError::kNonFinite, at + " is " + shown(t));
    if (!decimal_syntax(t)) return failure(ParseError::kNotANumber, at + " is not a number: " + shown(t));
    const std::string text(t);
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size())
      return failure(ParseError::kNotANumber, at + " is not a number: " + shown(t));
    if (!std::isfinite(v)) return failure(ParseError::kNonFinite, at + " overflows a double: " + shown(t));
    if (v < f.min || v > f.max)
      return failure(ParseError::kOutOfRange, at + " = " + shown(t) + " is outside its range");
    out.real = v;
    return std::nullopt;
  }
  if (f.kind == FieldKind::kHex) {
    const auto n = nonce_from_hex(t);
    if (n) {
      out.nonce = *n;
      return std::nullopt;
    }
    bool hex = true;
    for (char c : t) hex = hex && ((c >= '0' && c <= '9') || (c >= 'A' && c <= 'F') || (c >= 'a' && c <= 'f'));
    if (!hex) return failure(ParseError::kNotANumber, at + " is not hex digits: " + shown(t));
    return failure(ParseError::kOutOfRange, at + " has " + std::to_string(t.size()) + " hex digits, needs " +
                                                std::to_string(static_cast<std::size_t>(f.max)));
  }
  // Integers: unsigned decimal digits only. "-3" is a number outside the range; "1.5", "+3", "0x3" are not integers.
  if (names_non_finite(t)) return failure(ParseError::kNonFinite, at + " is " + shown(t));
  const bool negative = t[0] == '-';
  const std::string_view digits = negative ? t.substr(1) : t;
  bool all_digits = !digits.empty();
  for (char c : digits) all_digits = all_digits && is_digit(c);
  if (!all_digits) return failure(ParseError::kNotANumber, at + " is not an unsigned integer: " + shown(t));
  if (negative) return failure(ParseError::kOutOfRange, at + " is negative: " + shown(t));
  const std::string text(digits);
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE) return failure(ParseError::kOutOfRange, at + " does not fit 64 bits: " + shown(t));
  out.count = v;
  switch (f.kind) {
    case FieldKind::kFlag:
      if (v > 1) return failure(ParseError::kOutOfRange, at + " must be 0 or 1, got " + shown(t));
      break;
    case FieldKind::kBits: {
      const auto mask = static_cast<unsigned long long>(f.max);
      if ((v & ~mask) != 0)
        return failure(ParseError::kOutOfRange, at + " sets a bit outside " + std::to_string(mask) + ": " + shown(t));
      break;
    }
    default:
      break;
  }
  return std::nullopt;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

std::size_t field_width(FieldKind k) {
  switch (k) {
    case FieldKind::kCount:
      return 20;  // 2^64 - 1
    case FieldKind::kReal:
      return 24;  // "-1.2345678901234567e-308"
    case FieldKind::kFlag:
      return 1;
    case FieldKind::kBits:
      return 10;
    case FieldKind::kHex:
      return kNonceHexDigits;
  }
  return 24;
}

// The tag check of a link with one key for every sentence (no handshake): parse_sentence(..., auth).
class SingleKey final : public TagVerifier {
 public:
  explicit SingleKey(Authenticator& auth) : auth_(auth) {}
  std::string refusal(std::string_view, std::string_view signed_part, std::string_view tag_hex) override {
    if (auth_.verify(signed_part, tag_hex)) return "";
    return "the tag is not the HMAC-SHA256 of the sentence under this link's key";
  }

 private:
  Authenticator& auth_;
};

ParseResult parse(std::string_view line, std::size_t max_length, TagVerifier* verifier);

void append_real(std::string& out, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  out += buf;
}

}  // namespace

const char* to_string(ParseError e) {
  switch (e) {
    case ParseError::kTooLong:
      return "too_long";
    case ParseError::kTruncated:
      return "truncated";
    case ParseError::kBadFraming:
      return "bad_framing";
    case ParseError::kBadChecksum:
      return "bad_checksum";
    case ParseError::kUnknownSentence:
      return "unknown_sentence";
    case ParseError::kMissingField:
      return "missing_field";
    case ParseError::kExtraField:
      return "extra_field";
    case ParseError::kNotANumber:
      return "not_a_number";
    case ParseError::kNonFinite:
      return "non_finite";
    case ParseError::kOutOfRange:
      return "out_of_range";
    case ParseError::kUnauthenticated:
      return "unauthenticated";
    case ParseError::kBadTag:
      return "bad_tag";
  }
  return "unknown_error";
}

const std::vector<SentenceSpec>& sentence_specs() { return kSpecs; }

std::string describe_sentences() {
  std::ostringstream o;
  for (const auto& s : kSpecs) {
    o << "  $" << s.address << "  " << s.direction << "  " << s.summary << "\n";
    for (std::size_t i = 0; i < s.fields.size(); ++i) {
      const auto& f = s.fields[i];
      o << "    " << (i + 1) << ". " << f.name << " [" << f.unit << "] " << f.meaning << "\n";
    }
  }
  return o.str();
}

std::size_t longest_valid_sentence(bool tagged) {
  std::size_t longest = 0;
  for (const auto& s : kSpecs) {
    std::size_t n = 1 + std::string_view(s.address).size() + 3;   // '$', address, "*hh"
    for (const auto& f : s.fields) n += 1 + field_width(f.kind);  // ',' + field
    if (n > longest) longest = n;
  }
  return tagged ? longest + 1 + kTagHexDigits : longest;
}

std::uint8_t nmea_checksum(std::string_view body) {
  std::uint8_t x = 0;
  for (char c : body) x ^= static_cast<std::uint8_t>(c);
  return x;
}

bool is_tick_sentence(const Sentence& s) {
  return !std::holds_alternative<HelloSentence>(s) && !std::holds_alternative<HelloAnswerSentence>(s);
}

std::uint64_t tick_seq(const Sentence& s) {
  if (const auto* n = std::get_if<NavSentence>(&s)) return n->seq;
  if (const auto* c = std::get_if<ContactSentence>(&s)) return c->seq;
  if (const auto* d = std::get_if<DemandSentence>(&s)) return d->seq;
  return 0;
}

ParseResult parse_sentence(std::string_view line, std::size_t max_length, Authenticator* auth) {
  if (!auth) return parse(line, max_length, nullptr);
  SingleKey single(*auth);
  return parse(line, max_length, &single);
}

ParseResult parse_sentence(std::string_view line, std::size_t max_length, TagVerifier& verifier) {
  return parse(line, max_length, &verifier);
}

namespace {

ParseResult parse(std::string_view line, std::size_t max_length, TagVerifier* verifier) {
  if (line.size() > max_length)
    return failure(ParseError::kTooLong,
                   std::to_string(line.size()) + " bytes, the maximum is " + std::to_string(max_length));
  if (line.empty() || line[0] != '$') return failure(ParseError::kBadFraming, "the line does not start with '$'");
  const std::size_t star = line.find('*');
  if (star == std::string_view::npos) return failure(ParseError::kTruncated, "no '*' checksum trailer");
  const std::string_view body = line.substr(1, star - 1);
  std::string_view sum = line.substr(star + 1), tag;
  const bool tagged = sum.size() > 2 && sum[2] == '*';
  if (tagged) {
    tag = sum.substr(3);
    sum = sum.substr(0, 2);
  }
  if (sum.size() < 2) return failure(ParseError::kTruncated, "the checksum after '*' is cut short");
  if (sum.size() > 2) return failure(ParseError::kBadFraming, "text after the checksum");
  for (char c : body) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u > 0x7e || c == '$')
      return failure(ParseError::kBadFraming, "a byte outside printable ASCII or a '$' inside the sentence");
  }
  const int hi = hex_value(sum[0]), lo = hex_value(sum[1]);
  if (hi < 0 || lo < 0) return failure(ParseError::kBadChecksum, "the checksum is not two hex digits");
  const std::uint8_t expected = nmea_checksum(body);
  if (static_cast<std::uint8_t>(hi * 16 + lo) != expected) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "checksum %c%c, the sentence gives %02X", sum[0], sum[1], expected);
    return failure(ParseError::kBadChecksum, buf);
  }
  if (tagged) {
    bool hex = tag.size() == kTagHexDigits;
    for (char c : tag) hex = hex && hex_value(c) >= 0;
    if (!hex) return failure(ParseError::kBadTag, "the tag after the checksum is not 64 hex digits");
  }
  if (verifier) {
    // Before any field is read: with a key, nothing of an unauthenticated line is trusted. The
    // address only chooses the key the tag must be made with.
    if (!tagged) return failure(ParseError::kUnauthenticated, "no tag, and this link has a key");
    const std::string why = verifier->refusal(body.substr(0, body.find(',')), line.substr(0, star + 3), tag);
    if (!why.empty()) return failure(ParseError::kBadTag, why);
  }

  // Split the body: address, then fields.
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = body.find(',', start);
    parts.push_back(body.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  const SentenceSpec* spec = nullptr;
  std::size_t spec_index = 0;
  for (std::size_t i = 0; i < kSpecs.size(); ++i)
    if (parts[0] == kSpecs[i].address) spec = &kSpecs[i], spec_index = i;
  if (!spec) return failure(ParseError::kUnknownSentence, "address " + shown(parts[0]));
  const std::size_t nfields = parts.size() - 1;
  if (nfields < spec->fields.size())
    return failure(ParseError::kMissingField, std::string("$") + spec->address + " has " + std::to_string(nfields) +
                                                  " fields, needs " + std::to_string(spec->fields.size()));
  if (nfields > spec->fields.size())
    return failure(ParseError::kExtraField, std::string("$") + spec->address + " has " + std::to_string(nfields) +
                                                " fields, needs " + std::to_string(spec->fields.size()));
  std::vector<Value> v(spec->fields.size());
  for (std::size_t i = 0; i < spec->fields.size(); ++i)
    if (auto err = parse_field(spec->fields[i], i, parts[i + 1], v[i])) return *err;

  ParseResult r;
  r.tagged = tagged;
  switch (spec_index) {
    case 0: {
      NavSentence n;
      n.seq = v[0].count;
      n.stamp_s = v[1].real;
      n.x_m = v[2].real;
      n.y_m = v[3].real;
      n.psi_rad = v[4].real;
      n.u_mps = v[5].real;
      n.v_mps = v[6].real;
      n.r_radps = v[7].real;
      n.p_radps = v[8].real;
      n.phi_rad = v[9].real;
      n.rudder_rad = v[10].real;
      n.status = static_cast<std::uint32_t>(v[11].count);
      r.sentence = n;
      break;
    }
    case 1: {
      ContactSentence c;
      c.seq = v[0].count;
      c.stamp_s = v[1].real;
      c.x_m = v[2].real;
      c.y_m = v[3].real;
      c.valid = v[4].count == 1;
      c.range_m = v[5].real;
      c.bearing_rad = v[6].real;
      r.sentence = c;
      break;
    }
    case 2: {
      DemandSentence d;
      d.seq = v[0].count;
      d.stamp_s = v[1].real;
      d.delta_rad = v[2].real;
      d.failsafe = v[3].count == 1;
      r.sentence = d;
      break;
    }
    case 3:
      r.sentence = HelloSentence{v[0].nonce};
      break;
    default:
      r.sentence = HelloAnswerSentence{v[0].nonce, v[1].nonce};
      break;
  }
  return r;
}

}  // namespace

std::string encode(const Sentence& s, Authenticator* auth) {
  std::string body;
  auto sep = [&] { body += ','; };
  if (const auto* n = std::get_if<NavSentence>(&s)) {
    body = "PAUVN,";
    body += std::to_string(n->seq);
    for (double d : {n->stamp_s, n->x_m, n->y_m, n->psi_rad, n->u_mps, n->v_mps, n->r_radps, n->p_radps, n->phi_rad,
                     n->rudder_rad}) {
      sep();
      append_real(body, d);
    }
    sep();
    body += std::to_string(n->status);
  } else if (const auto* c = std::get_if<ContactSentence>(&s)) {
    body = "PAUVS,";
    body += std::to_string(c->seq);
    for (double d : {c->stamp_s, c->x_m, c->y_m}) {
      sep();
      append_real(body, d);
    }
    body += c->valid ? ",1" : ",0";
    for (double d : {c->range_m, c->bearing_rad}) {
      sep();
      append_real(body, d);
    }
  } else if (const auto* h = std::get_if<HelloSentence>(&s)) {
    body = std::string(kHelloAddress) + "," + to_hex(h->vehicle_nonce);
  } else if (const auto* a = std::get_if<HelloAnswerSentence>(&s)) {
    body = std::string(kHelloAnswerAddress) + "," + to_hex(a->vehicle_nonce) + "," + to_hex(a->bridge_nonce);
  } else {
    const auto& d = std::get<DemandSentence>(s);
    body = "PAUVR,";
    body += std::to_string(d.seq);
    sep();
    append_real(body, d.stamp_s);
    sep();
    append_real(body, d.delta_rad);
    body += d.failsafe ? ",1" : ",0";
  }
  char sum[8];
  std::snprintf(sum, sizeof sum, "*%02X", nmea_checksum(body));
  std::string line = "$" + body + sum;
  if (auth) line += "*" + auth->tag_hex(line);
  return line + "\r\n";
}

std::uint64_t ErrorCounts::total() const {
  std::uint64_t n = 0;
  for (auto c : by_class) n += c;
  return n;
}

std::string ErrorCounts::summary() const {
  std::string s;
  for (std::size_t i = 0; i < kParseErrorCount; ++i) {
    if (by_class[i] == 0) continue;
    if (!s.empty()) s += ", ";
    s += std::string(to_string(static_cast<ParseError>(i))) + " " + std::to_string(by_class[i]);
  }
  return s.empty() ? "none" : s;
}

}  // namespace auv::link

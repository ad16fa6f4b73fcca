// The vehicle link protocol: framing, checksum, every malformed-input class, the exact round trip of
// doubles, the line assembler, and a bounded random-input (fuzz-style) run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <random>

#include "line_assembler.hpp"
#include "vehicle_protocol.hpp"

using namespace auv::link;

namespace {

constexpr std::size_t kMax = 512;

// Frames a body with its (correct) checksum, no terminator.
std::string framed(const std::string& body) {
  char sum[4];
  std::snprintf(sum, sizeof sum, "%02X", nmea_checksum(body));
  return "$" + body + "*" + sum;
}

// encode() without its CR LF.
std::string line_of(const Sentence& s) {
  std::string l = encode(s);
  return l.substr(0, l.size() - 2);
}

NavSentence sample_nav() {
  NavSentence n;
  n.seq = 42;
  n.stamp_s = 21.0;
  n.x_m = 31.5;
  n.y_m = 187.25;
  n.psi_rad = -0.1;
  n.u_mps = 1.5;
  n.v_mps = 0.01;
  n.r_radps = -0.002;
  n.p_radps = 0.0003;
  n.phi_rad = 0.004;
  n.rudder_rad = 0.2;
  n.status = 2;
  return n;
}

ParseError error_of(const std::string& line) {
  const ParseResult r = parse_sentence(line, kMax);
  EXPECT_FALSE(r.ok()) << line;
  EXPECT_FALSE(r.detail.empty()) << line;
  return r.error;
}

// A nav sentence with field i (1-based) replaced by text, with a correct checksum.
std::string nav_with_field(std::size_t i, const std::string& text) {
  std::string body = line_of(sample_nav()).substr(1);
  body = body.substr(0, body.find('*'));
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t c; (c = body.find(',', start)) != std::string::npos; start = c + 1)
    parts.push_back(body.substr(start, c - start));
  parts.push_back(body.substr(start));
  parts.at(i) = text;
  std::string out = parts[0];
  for (std::size_t k = 1; k < parts.size(); ++k) out += "," + parts[k];
  return framed(out);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST(VehicleProtocol, ChecksumIsTheXorBetweenDollarAndStar) {
  // The classic NMEA example: $GPGGA... is not ours, so check the definition on a short body.
  EXPECT_EQ(nmea_checksum("PAUVR,0,0,0,0"),
            'P' ^ 'A' ^ 'U' ^ 'V' ^ 'R' ^ ',' ^ '0' ^ ',' ^ '0' ^ ',' ^ '0' ^ ',' ^ '0');
  const std::string l = encode(DemandSentence{7, 3.5, 0.125, false});
  EXPECT_EQ(l, "$PAUVR,7,3.5,0.125,0*" +
                   framed("PAUVR,7,3.5,0.125,0").substr(framed("PAUVR,7,3.5,0.125,0").size() - 2) + "\r\n");
  EXPECT_EQ(l.substr(l.size() - 2), "\r\n");
}

TEST(VehicleProtocol, DocumentedExampleLinesParse) {
  // The example lines of docs/vehicle-protocol.md, checksums included.
  const ParseResult n = parse_sentence(
      "$PAUVN,42,21,31.5,187.25,-0.10000000000000001,1.5,0.01,-0.002,0.00029999999999999997,0.0040000000000000001,0."
      "20000000000000001,2*46",
      kMax);
  ASSERT_TRUE(n.ok()) << n.detail;
  EXPECT_EQ(std::get<NavSentence>(*n.sentence).seq, 42u);
  EXPECT_EQ(line_of(sample_nav()),
            "$PAUVN,42,21,31.5,187.25,-0.10000000000000001,1.5,0.01,-0.002,0.00029999999999999997,0."
            "0040000000000000001,0.20000000000000001,2*46");
  const ParseResult s = parse_sentence("$PAUVS,42,21,31.5,10,1,177.25,-1.5707963267948966*6D", kMax);
  ASSERT_TRUE(s.ok()) << s.detail;
  const ParseResult r = parse_sentence("$PAUVR,42,21,0.087266462599716474,0*64", kMax);
  ASSERT_TRUE(r.ok()) << r.detail;
  EXPECT_EQ(encode(DemandSentence{42, 21, 5.0 * M_PI / 180.0, false}), "$PAUVR,42,21,0.087266462599716474,0*64\r\n");
  EXPECT_EQ(encode(DemandSentence{42, 21, 0.0, true}), "$PAUVR,42,21,0,1*44\r\n");
  EXPECT_DOUBLE_EQ(std::get<DemandSentence>(*r.sentence).delta_rad, 5.0 * M_PI / 180.0);
}

TEST(VehicleProtocol, RoundTripGivesBackEveryDoubleBitForBit) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> pos(-1e7, 1e7), ang(-M_PI, M_PI), small(-1, 1), stamp(0, 1e6);
  auto in_range = [&](double v, double lim) { return std::clamp(v, -lim, lim); };
  for (int i = 0; i < 20000; ++i) {
    NavSentence n;
    n.seq = rng();
    n.stamp_s = stamp(rng);
    n.x_m = pos(rng);
    n.y_m = pos(rng);
    n.psi_rad = ang(rng);
    n.u_mps = small(rng) * 20;
    n.v_mps = small(rng) * 1e-300;  // subnormal-adjacent magnitudes too
    n.r_radps = in_range(small(rng) * std::pow(10.0, -static_cast<double>(rng() % 300)), 10);
    n.p_radps = (i % 2) ? -0.0 : 0.0;
    n.phi_rad = std::nextafter(M_PI, 0.0);
    n.rudder_rad = std::ldexp(small(rng), -1074 + static_cast<int>(rng() % 1075));
    n.status = static_cast<std::uint32_t>(rng() % 8);
    const ParseResult r = parse_sentence(line_of(n), kMax);
    ASSERT_TRUE(r.ok()) << line_of(n) << ": " << r.detail;
    const auto& m = std::get<NavSentence>(*r.sentence);
    EXPECT_EQ(m.seq, n.seq);
    EXPECT_EQ(m.status, n.status);
    for (auto [a, b] : {std::pair{m.stamp_s, n.stamp_s},
                        {m.x_m, n.x_m},
                        {m.y_m, n.y_m},
                        {m.psi_rad, n.psi_rad},
                        {m.u_mps, n.u_mps},
                        {m.v_mps, n.v_mps},
                        {m.r_radps, n.r_radps},
                        {m.p_radps, n.p_radps},
                        {m.phi_rad, n.phi_rad},
                        {m.rudder_rad, n.rudder_rad}})
      ASSERT_TRUE(same_bits(a, b)) << a << " vs " << b;
  }
  ContactSentence c{9, 4.5, -3.25, 1e-9, true, 1234.5, -M_PI};
  const auto rc = parse_sentence(line_of(c), kMax);
  ASSERT_TRUE(rc.ok()) << rc.detail;
  const auto& cc = std::get<ContactSentence>(*rc.sentence);
  EXPECT_TRUE(cc.valid);
  EXPECT_TRUE(same_bits(cc.bearing_rad, -M_PI));
  EXPECT_TRUE(same_bits(cc.y_m, 1e-9));
  DemandSentence d{18446744073709551615ull, 0.5, -0.43633231299858238, true};
  const auto rd = parse_sentence(line_of(d), kMax);
  ASSERT_TRUE(rd.ok()) << rd.detail;
  EXPECT_EQ(std::get<DemandSentence>(*rd.sentence).seq, d.seq);
  EXPECT_TRUE(std::get<DemandSentence>(*rd.sentence).failsafe);
  EXPECT_TRUE(same_bits(std::get<DemandSentence>(*rd.sentence).delta_rad, d.delta_rad));
}

TEST(VehicleProtocol, LongestSentenceFitsTheDefaultLimit) {
  NavSentence n;
  n.seq = std::numeric_limits<std::uint64_t>::max();
  for (double* f :
       {&n.stamp_s, &n.x_m, &n.y_m, &n.psi_rad, &n.u_mps, &n.v_mps, &n.r_radps, &n.p_radps, &n.phi_rad, &n.rudder_rad})
    *f = -1.2345678901234567e-300;
  n.status = 7;
  EXPECT_LE(line_of(n).size(), longest_valid_sentence());
  EXPECT_LE(longest_valid_sentence(), kMax);
}

TEST(VehicleProtocol, WrongChecksumIsRejected) {
  std::string l = line_of(sample_nav());
  l[l.size() - 1] = l[l.size() - 1] == '0' ? '1' : '0';
  EXPECT_EQ(error_of(l), ParseError::kBadChecksum);
  std::string flipped = line_of(sample_nav());
  flipped[10] = flipped[10] == '1' ? '2' : '1';  // a digit changed in transit
  EXPECT_EQ(error_of(flipped), ParseError::kBadChecksum);
  EXPECT_EQ(error_of(line_of(sample_nav()).substr(0, line_of(sample_nav()).size() - 2) + "ZZ"),
            ParseError::kBadChecksum);
  // Lower-case hex is read too (some senders write it).
  std::string lower = framed("PAUVR,1,0.5,0,0");
  for (auto& ch : lower)
    if (ch >= 'A' && ch <= 'F' && &ch > &lower[lower.find('*')]) ch = static_cast<char>(ch - 'A' + 'a');
  EXPECT_TRUE(parse_sentence(lower, kMax).ok());
}

TEST(VehicleProtocol, TruncatedLineIsRejected) {
  const std::string l = line_of(sample_nav());
  EXPECT_EQ(error_of(l.substr(0, 40)), ParseError::kTruncated);            // cut inside the fields
  EXPECT_EQ(error_of(l.substr(0, l.size() - 1)), ParseError::kTruncated);  // one checksum digit left
  EXPECT_EQ(error_of(l.substr(0, l.size() - 2)), ParseError::kTruncated);  // '*' and nothing after
  EXPECT_EQ(error_of("$"), ParseError::kTruncated);
}

TEST(VehicleProtocol, MissingFieldIsRejected) {
  EXPECT_EQ(error_of(framed("PAUVN,42,21,31.5,187.25,-0.1,1.5,0.01,-0.002,0.0003,0.004,0.2")),
            ParseError::kMissingField);
  EXPECT_EQ(error_of(framed("PAUVR,1,0.5,0")), ParseError::kMissingField);
  EXPECT_EQ(error_of(framed("PAUVS")), ParseError::kMissingField);
  EXPECT_EQ(error_of(nav_with_field(5, "")), ParseError::kMissingField);  // a null field
  EXPECT_EQ(error_of(framed("PAUVR,1,0.5,0,0,7")), ParseError::kExtraField);
}

TEST(VehicleProtocol, FieldThatIsNotANumberIsRejected) {
  for (const char* bad : {"abc", "1.5m", " 1.5", "1.5 ", "0x1p3", "1e", "e5", ".", "-", "1..2", "1,5"}) {
    if (std::string(bad) == "1,5") continue;  // a comma makes a field: an extra-field case
    EXPECT_EQ(error_of(nav_with_field(3, bad)), ParseError::kNotANumber) << bad;
  }
  EXPECT_EQ(error_of(nav_with_field(1, "4.2")), ParseError::kNotANumber);  // seq must be an integer
  EXPECT_EQ(error_of(nav_with_field(1, "+4")), ParseError::kNotANumber);
  EXPECT_EQ(error_of(nav_with_field(12, "two")), ParseError::kNotANumber);
  EXPECT_EQ(error_of(framed("PAUVR,1,0.5,0,yes")), ParseError::kNotANumber);
  // Forms that are numbers: accepted.
  for (const char* good : {"1", "-1", "+1.5", ".5", "5.", "1e3", "1E-3", "-0"})
    EXPECT_TRUE(parse_sentence(nav_with_field(3, good), kMax).ok()) << good;
}

TEST(VehicleProtocol, NanAndInfinityAreRejected) {
  for (const char* bad : {"nan", "NaN", "-nan", "inf", "-inf", "Infinity", "1e999", "-1e400"})
    EXPECT_EQ(error_of(nav_with_field(4, bad)), ParseError::kNonFinite) << bad;
  EXPECT_EQ(error_of(nav_with_field(1, "nan")), ParseError::kNonFinite);
  EXPECT_EQ(error_of(framed("PAUVR,1,0.5,nan,0")), ParseError::kNonFinite);
}

TEST(VehicleProtocol, OutOfRangeValuesAreRejected) {
  EXPECT_EQ(error_of(nav_with_field(5, "3.2")), ParseError::kOutOfRange);                   // psi beyond pi
  EXPECT_EQ(error_of(nav_with_field(3, "1e8")), ParseError::kOutOfRange);                   // x beyond 1e7 m
  EXPECT_EQ(error_of(nav_with_field(6, "25")), ParseError::kOutOfRange);                    // u beyond 20 m/s
  EXPECT_EQ(error_of(nav_with_field(2, "-1")), ParseError::kOutOfRange);                    // negative time
  EXPECT_EQ(error_of(nav_with_field(1, "-1")), ParseError::kOutOfRange);                    // negative seq
  EXPECT_EQ(error_of(nav_with_field(1, "18446744073709551616")), ParseError::kOutOfRange);  // 2^64
  EXPECT_EQ(error_of(nav_with_field(12, "8")), ParseError::kOutOfRange);            // STATUS_HARDWARE is the bridge's
  EXPECT_EQ(error_of(framed("PAUVR,1,0.5,1.6,0")), ParseError::kOutOfRange);        // beyond 90 deg
  EXPECT_EQ(error_of(framed("PAUVR,1,0.5,0,2")), ParseError::kOutOfRange);          // a flag is 0 or 1
  EXPECT_EQ(error_of(framed("PAUVS,1,0.5,0,0,1,-3,0")), ParseError::kOutOfRange);   // negative range
  EXPECT_TRUE(parse_sentence(nav_with_field(5, "3.1415926535897931"), kMax).ok());  // pi itself is in
}

TEST(VehicleProtocol, UnknownSentenceIsRejected) {
  EXPECT_EQ(error_of(framed("GPGGA,1,2,3")), ParseError::kUnknownSentence);
  EXPECT_EQ(error_of(framed("PAUVX,1,0.5,0,0")), ParseError::kUnknownSentence);
  EXPECT_EQ(error_of(framed("pauvr,1,0.5,0,0")), ParseError::kUnknownSentence);
  EXPECT_EQ(error_of(framed("")), ParseError::kUnknownSentence);
}

TEST(VehicleProtocol, TooLongLineIsRejected) {
  const std::string l = framed("PAUVR,1,0.5,0," + std::string(600, '0'));
  EXPECT_EQ(error_of(l), ParseError::kTooLong);
}

TEST(VehicleProtocol, BadFramingIsRejected) {
  EXPECT_EQ(error_of("PAUVR,1,0.5,0,0*00"), ParseError::kBadFraming);  // no '$'
  EXPECT_EQ(error_of(""), ParseError::kBadFraming);
  EXPECT_EQ(error_of(framed("PAUVR,1,0.5,0,0") + "xx"), ParseError::kBadFraming);  // text after the checksum
  std::string ctl = framed("PAUVR,1,0.5,0,0");
  ctl[3] = '\x01';
  EXPECT_EQ(error_of(ctl), ParseError::kBadFraming);
  std::string high = framed("PAUVR,1,0.5,0,0");
  high[3] = '\xe9';
  EXPECT_EQ(error_of(high), ParseError::kBadFraming);
}

TEST(LineAssembler, CutsLinesOnCrLfAndAcrossChunks) {
  LineAssembler a(kMax);
  std::vector<LinkEvent> ev;
  const std::string l = encode(DemandSentence{1, 0.5, 0.1, false});
  a.feed(l.substr(0, 5), ev);
  EXPECT_TRUE(ev.empty());
  a.feed(l.substr(5) + l + "\n\r\n", ev);
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_TRUE(ev[0].is_line && ev[1].is_line);
  EXPECT_EQ(ev[0].line + "\r\n", l);
}

TEST(LineAssembler, DollarInsideALineDropsTheFragmentAsTruncated) {
  LineAssembler a(kMax);
  std::vector<LinkEvent> ev;
  const std::string l = encode(DemandSentence{1, 0.5, 0.1, false});
  a.feed(l.substr(0, 9) + l, ev);  // the sender restarted mid-line
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_FALSE(ev[0].is_line);
  EXPECT_EQ(ev[0].error, ParseError::kTruncated);
  EXPECT_TRUE(ev[1].is_line);
  EXPECT_TRUE(parse_sentence(ev[1].line, kMax).ok());
  ev.clear();
  a.feed("noise$", ev);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].error, ParseError::kBadFraming);
}

TEST(LineAssembler, OverlongLineIsDroppedOnceAndTheNextLineSurvives) {
  LineAssembler a(64);
  std::vector<LinkEvent> ev;
  const std::string good = encode(DemandSentence{1, 0.5, 0.1, false});
  a.feed("$" + std::string(1000, 'A') + "\r\n" + good, ev);
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].error, ParseError::kTooLong);
  EXPECT_TRUE(ev[1].is_line);
}

TEST(LineAssembler, DatagramEndingMidLineIsTruncated) {
  LineAssembler a(kMax);
  std::vector<LinkEvent> ev;
  const std::string l = encode(DemandSentence{1, 0.5, 0.1, false});
  a.feed(l + l.substr(0, 12), ev);
  a.end_of_packet(ev);
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_TRUE(ev[0].is_line);
  EXPECT_EQ(ev[1].error, ParseError::kTruncated);
  ev.clear();
  a.feed(l.substr(12), ev);  // the rest, in the next datagram: not glued to the old fragment
  a.end_of_packet(ev);
  ASSERT_EQ(ev.size(), 1u);
  ASSERT_TRUE(ev[0].is_line);
  EXPECT_EQ(parse_sentence(ev[0].line, kMax).error, ParseError::kBadFraming);
}

TEST(SentenceReader, CountsEveryMalformedClassOnAStream) {
  SentenceReader reader(kMax);
  const std::string good = encode(sample_nav());
  std::string bad_sum = good;
  bad_sum[bad_sum.size() - 3] = bad_sum[bad_sum.size() - 3] == '0' ? '1' : '0';
  const std::string stream = good + bad_sum + good.substr(0, 30) + "\r\n" + framed("PAUVR,1,0.5,0") + "\r\n" +
                             nav_with_field(4, "north") + "\r\n" + framed("PAUVQ,1") + "\r\n" + "$" +
                             std::string(700, '7') + "\r\n" + nav_with_field(4, "nan") + "\r\n" +
                             nav_with_field(5, "9") + "\r\n" + good;
  ErrorCounts counts;
  int accepted = 0;
  for (const auto& r : reader.feed(stream, false)) {
    if (r.sentence) ++accepted;
    else counts.add(r.error);
  }
  EXPECT_EQ(accepted, 2);
  for (ParseError e :
       {ParseError::kBadChecksum, ParseError::kTruncated, ParseError::kMissingField, ParseError::kNotANumber,
        ParseError::kUnknownSentence, ParseError::kTooLong, ParseError::kNonFinite, ParseError::kOutOfRange})
    EXPECT_EQ(counts[e], 1u) << to_string(e);
  EXPECT_EQ(counts.total(), 8u);
  EXPECT_NE(counts.summary().find("bad_checksum 1"), std::string::npos);
}

// Bounded fuzz-style run (the libFuzzer target tests/fuzz/nmea_fuzz.cpp does the same without a
// bound): random bytes and mutated valid lines through the assembler and parser. Nothing may crash,
// and whatever is accepted must be a sentence that re-encodes and parses to itself, in range.
TEST(VehicleProtocolFuzz, RandomAndMutatedLinesNeverCrashNorPassGarbage) {
  std::mt19937_64 rng(20240601);
  const std::vector<std::string> seeds = {
      line_of(sample_nav()), line_of(ContactSentence{3, 1.5, 10, -20, true, 22.4, 2.0}),
      line_of(DemandSentence{3, 1.5, -0.3, false}), line_of(DemandSentence{4, 2.0, 0, true})};
  const std::string alphabet = "$*,.-+eE0123456789ABCDEFPAUVNRS\r\nnaif \x01\xff";
  SentenceReader reader(kMax);
  std::uint64_t accepted_random = 0, accepted_mutated = 0;
  auto check_accepted = [&](const Sentence& s) {
    // An accepted sentence is in range and round-trips exactly: no garbage gets through half-parsed.
    const std::string again = encode(s);
    const ParseResult r = parse_sentence(again.substr(0, again.size() - 2), kMax);
    ASSERT_TRUE(r.ok()) << again;
    ASSERT_EQ(encode(*r.sentence), again);
    if (const auto* n = std::get_if<NavSentence>(&s)) {
      ASSERT_TRUE(std::isfinite(n->x_m) && std::abs(n->psi_rad) <= M_PI && n->status <= 7);
    } else if (const auto* d = std::get_if<DemandSentence>(&s)) {
      ASSERT_TRUE(std::isfinite(d->delta_rad) && std::abs(d->delta_rad) <= M_PI / 2);
    }
  };
  for (int i = 0; i < 200000; ++i) {
    std::string line;
    const bool random = i % 2 == 0;
    if (random) {
      const std::size_t n = rng() % 120;
      for (std::size_t k = 0; k < n; ++k)
        line += (rng() % 4 == 0) ? static_cast<char>(rng() % 256) : alphabet[rng() % alphabet.size()];
    } else {
      line = seeds[rng() % seeds.size()];
      const int mutations = 1 + static_cast<int>(rng() % 3);
      for (int m = 0; m < mutations && !line.empty(); ++m) {
        const std::size_t at = rng() % line.size();
        switch (rng() % 5) {
          case 0:
            line[at] = alphabet[rng() % alphabet.size()];
            break;  // replace
          case 1:
            line.insert(at, 1, alphabet[rng() % alphabet.size()]);
            break;  // insert
          case 2:
            line.erase(at, 1);
            break;  // delete
          case 3:
            line.resize(at);
            break;  // truncate
          default:
            line[at] = static_cast<char>(line[at] ^ (1 << (rng() % 8)));  // bit flip
        }
      }
    }
    const ParseResult direct = parse_sentence(line, kMax);
    if (direct.ok()) {
      check_accepted(*direct.sentence);
      (random ? accepted_random : accepted_mutated)++;
    } else {
      ASSERT_LT(static_cast<std::size_t>(direct.error), kParseErrorCount);
    }
    for (const auto& r : reader.feed(line + ((rng() % 3) ? "\r\n" : ""), rng() % 7 == 0))
      if (r.sentence) check_accepted(*r.sentence);
  }
  // Random bytes never make a valid sentence; a mutated one gets through only when the 8-bit XOR
  // checksum cannot see the change (e.g. two digits swapped), and then it is still well-formed.
  // With this seed 447 of the 100000 mutated lines pass: mutations that change nothing (a digit
  // into itself, an insert then a delete) or that the XOR cannot see. A parser that skipped the
  // checksum would pass every mutated digit.
  EXPECT_EQ(accepted_random, 0u);
  EXPECT_LT(accepted_mutated, 2000u) << accepted_mutated;
  std::cout << "[ fuzz     ] " << accepted_mutated << " of 100000 mutated lines accepted\n";
}

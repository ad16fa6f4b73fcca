// The handshake of a link with a key (docs/vehicle-protocol.md, "Authentication"): the session key
// and its test vector, the hello and its answer on the wire, and each end's rules: a tick sentence
// of another session is refused, a replayed answer with a foreign nonce is ignored, a repeated hello
// is answered with the same bridge nonce, and a replayed hello cannot take the session.
#include <gtest/gtest.h>

#include <set>

#include "bridge_logic.hpp"
#include "line_assembler.hpp"
#include "link_auth.hpp"
#include "link_handshake.hpp"
#include "vehicle_protocol.hpp"

using namespace auv::link;

namespace {

// The test vector of docs/vehicle-protocol.md ("Authentication"): the session key, computed with
//   { printf '%s' auv-link-session; printf '%s%s' "$NV" "$NB" | xxd -r -p; } |
//     openssl dgst -sha256 -mac HMAC -macopt hexkey:$KEY  (one command line)
// and the tags, with printf '%s' "$LINE" | openssl dgst -sha256 -mac HMAC -macopt hexkey:$KEY
// (the hello and its answer) or hexkey:$SESSION (the demand).
const char* kKeyHex = "000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f";
const char* kVehicleNonce = "00112233445566778899AABBCCDDEEFF";
const char* kBridgeNonce = "FFEEDDCCBBAA99887766554433221100";
const char* kSessionKey = "5E4BC3BB60655C2E99423B348A487D2278DB753A06610B33FC34F24DCEFF6E90";
const char* kHelloLine = "$PAUVH,00112233445566778899AABBCCDDEEFF*76";
const char* kHelloTag = "23DDE0C74A68CA09A905A04060221E5B836B5CBCD3254CBE94BAA68D0FC7D8F8";
const char* kAnswerLine = "$PAUVA,00112233445566778899AABBCCDDEEFF,FFEEDDCCBBAA99887766554433221100*53";
const char* kAnswerTag = "F731382717BFB6AC2B702CD778A5F013B92D6E404C1669F5C8649CAB07BD375D";
const char* kDemandLine = "$PAUVR,42,21,0.087266462599716474,0*64";
const char* kDemandSessionTag = "558E9DC8129D981A551B674C29806BC3E2919AEF982B1900611A672FFFE18D32";

LinkKey key() { return LinkKey::from_hex(kKeyHex); }
Nonce nonce(const char* hex) { return *nonce_from_hex(hex); }
Nonce nonce_of(std::uint8_t b) {
  Nonce n{};
  n.fill(b);
  return n;
}

std::string hex_of(const std::vector<std::uint8_t>& bytes) {
  static const char kHex[] = "0123456789ABCDEF";
  std::string s;
  for (auto b : bytes) s += {kHex[b >> 4], kHex[b & 0xf]};
  return s;
}

// A line as on the wire without its CR LF.
std::string line_of(const Sentence& s, Authenticator* auth) {
  std::string l = encode(s, auth);
  return l.substr(0, l.size() - 2);
}

NavSentence nav(std::uint64_t k) {
  NavSentence n;
  n.seq = k;
  n.stamp_s = 0.5 * static_cast<double>(k);
  n.u_mps = 1.5;
  return n;
}

ParseResult parse_with(TagVerifier& v, const std::string& line) { return parse_sentence(line, 512, v); }

}  // namespace

TEST(LinkSession, DocumentedTestVector) {
  const LinkKey k = key();
  const LinkKey s = session_key(k, nonce(kVehicleNonce), nonce(kBridgeNonce));
  EXPECT_EQ(hex_of(s.bytes()), kSessionKey);
  Authenticator link_auth(k), session_auth(s);
  EXPECT_EQ(line_of(HelloSentence{nonce(kVehicleNonce)}, &link_auth), std::string(kHelloLine) + "*" + kHelloTag);
  EXPECT_EQ(line_of(HelloAnswerSentence{nonce(kVehicleNonce), nonce(kBridgeNonce)}, &link_auth),
            std::string(kAnswerLine) + "*" + kAnswerTag);
  EXPECT_EQ(line_of(DemandSentence{42, 21, 0.087266462599716474, false}, &session_auth),
            std::string(kDemandLine) + "*" + kDemandSessionTag);
  // The order of the nonces and each of their bits matter.
  EXPECT_NE(session_key(k, nonce(kBridgeNonce), nonce(kVehicleNonce)).bytes(), s.bytes());
  Nonce other = nonce(kBridgeNonce);
  other[15] ^= 1;
  EXPECT_NE(session_key(k, nonce(kVehicleNonce), other).bytes(), s.bytes());
}

TEST(LinkSession, NoncesAreFreshAndReadInEitherCase) {
  std::set<Nonce> seen;
  for (int i = 0; i < 100; ++i) seen.insert(random_nonce());
  EXPECT_EQ(seen.size(), 100u);
  EXPECT_EQ(to_hex(nonce(kVehicleNonce)), kVehicleNonce);
  EXPECT_EQ(nonce_from_hex("00112233445566778899aabbccddeeff"), nonce(kVehicleNonce));
  EXPECT_FALSE(nonce_from_hex("00112233445566778899AABBCCDDEEF"));
  EXPECT_FALSE(nonce_from_hex("00112233445566778899AABBCCDDEEFG"));
}

TEST(LinkSession, HelloAndAnswerAreSentencesOfTheTable) {
  const ParseResult h = parse_sentence(kHelloLine, 512);
  ASSERT_TRUE(h.ok()) << h.detail;
  EXPECT_EQ(std::get<HelloSentence>(*h.sentence).vehicle_nonce, nonce(kVehicleNonce));
  EXPECT_FALSE(is_tick_sentence(*h.sentence));
  const ParseResult a = parse_sentence(kAnswerLine, 512);
  ASSERT_TRUE(a.ok()) << a.detail;
  EXPECT_EQ(std::get<HelloAnswerSentence>(*a.sentence).bridge_nonce, nonce(kBridgeNonce));
  const auto error = [](const std::string& body) {
    char sum[4];
    std::snprintf(sum, sizeof sum, "%02X", nmea_checksum(body));
    return parse_sentence("$" + body + "*" + sum, 512).error;
  };
  EXPECT_EQ(error("PAUVH,00112233445566778899AABBCCDDEE"), ParseError::kOutOfRange);  // 15 bytes
  EXPECT_EQ(error("PAUVH,00112233445566778899AABBCCDDEEXX"), ParseError::kNotANumber);
  EXPECT_EQ(error("PAUVH,"), ParseError::kMissingField);
  EXPECT_EQ(error("PAUVH,00112233445566778899AABBCCDDEEFF,1"), ParseError::kExtraField);
  EXPECT_EQ(error("PAUVA,00112233445566778899AABBCCDDEEFF"), ParseError::kMissingField);
  // A tagged hello still fits the shortest line limit a key allows.
  Authenticator auth(key());
  EXPECT_LE(line_of(HelloAnswerSentence{}, &auth).size(), longest_valid_sentence(true));
  EXPECT_NE(describe_sentences().find("$PAUVH"), std::string::npos);
  EXPECT_NE(describe_sentences().find("$PAUVA"), std::string::npos);
}

TEST(BridgeHandshake, TickSentencesOfAnotherSessionOrUnderTheLinkKeyAreBadTags) {
  const LinkKey k = key();
  const Nonce nv = nonce_of(1), nb = nonce_of(2);
  BridgeHandshake bridge(k, nb);
  Authenticator link_auth(k), session(session_key(k, nv, nb)), other_run(session_key(k, nv, nonce_of(3)));
  // Before any hello there is no session key: refused.
  EXPECT_EQ(parse_with(bridge, line_of(nav(0), &session)).error, ParseError::kBadTag);
  const HelloOutcome h = bridge.on_hello(HelloSentence{nv});
  EXPECT_EQ(h.kind, HelloKind::kNew);
  ASSERT_TRUE(h.answer);
  EXPECT_EQ(h.answer->vehicle_nonce, nv);
  EXPECT_EQ(h.answer->bridge_nonce, nb);
  EXPECT_FALSE(bridge.established());
  // Under the link's key, or under the session key of another run (another bridge nonce): refused,
  // and the session is still open.
  EXPECT_EQ(parse_with(bridge, line_of(nav(0), &link_auth)).error, ParseError::kBadTag);
  EXPECT_EQ(parse_with(bridge, line_of(nav(0), &other_run)).error, ParseError::kBadTag);
  EXPECT_FALSE(bridge.established());
  // This run's: taken, and it settles the session.
  EXPECT_TRUE(parse_with(bridge, line_of(nav(0), &session)).ok());
  EXPECT_TRUE(bridge.established());
  EXPECT_EQ(bridge.vehicle_nonce(), nv);
  EXPECT_EQ(bridge.session_key()->bytes(), session_key(k, nv, nb).bytes());
  const ParseResult r = parse_with(bridge, line_of(nav(1), &other_run));
  EXPECT_EQ(r.error, ParseError::kBadTag);
  EXPECT_NE(r.detail.find("session key"), std::string::npos) << r.detail;
  // The handshake's own sentences stay under the link's key.
  EXPECT_TRUE(parse_with(bridge, line_of(HelloSentence{nv}, &link_auth)).ok());
  EXPECT_EQ(parse_with(bridge, line_of(HelloSentence{nv}, &session)).error, ParseError::kBadTag);
  EXPECT_EQ(parse_with(bridge, line_of(nav(1), nullptr)).error, ParseError::kUnauthenticated);
}

TEST(BridgeHandshake, RepeatedHelloIsAnsweredWithTheSameBridgeNonceAndAForeignOneNotOnceSettled) {
  const LinkKey k = key();
  const Nonce nv = nonce_of(1), nb = nonce_of(2);
  BridgeHandshake bridge(k, nb);
  const HelloOutcome first = bridge.on_hello(HelloSentence{nv});
  const HelloOutcome again = bridge.on_hello(HelloSentence{nv});  // the answer was lost
  EXPECT_EQ(again.kind, HelloKind::kRepeat);
  ASSERT_TRUE(again.answer);
  EXPECT_EQ(again.answer->bridge_nonce, first.answer->bridge_nonce);
  Authenticator session(session_key(k, nv, nb));
  ASSERT_TRUE(parse_with(bridge, line_of(nav(0), &session)).ok());
  const HelloOutcome settled = bridge.on_hello(HelloSentence{nv});
  EXPECT_EQ(settled.kind, HelloKind::kRepeat);
  ASSERT_TRUE(settled.answer);
  EXPECT_EQ(settled.answer->bridge_nonce, nb);
  // Another run's hello mid-mission: counted, not answered, and the session stays.
  const HelloOutcome foreign = bridge.on_hello(HelloSentence{nonce_of(9)});
  EXPECT_EQ(foreign.kind, HelloKind::kForeign);
  EXPECT_FALSE(foreign.answer);
  EXPECT_EQ(bridge.foreign_hellos(), 1u);
  EXPECT_EQ(bridge.hellos(), 4u);
  EXPECT_EQ(bridge.vehicle_nonce(), nv);
  EXPECT_TRUE(parse_with(bridge, line_of(nav(1), &session)).ok());
}

TEST(BridgeHandshake, AHelloReplayedBeforeTheVehiclesOwnCannotTakeTheSession) {
  // A recording of another run's hello, sent before the vehicle's: both are answered, and the session
  // is the one the vehicle's first tick sentence is tagged for (nobody without the key can tag one
  // for the replayed nonce's).
  const LinkKey k = key();
  const Nonce replayed = nonce_of(7), nv = nonce_of(1), nb = nonce_of(2);
  BridgeHandshake bridge(k, nb);
  EXPECT_EQ(bridge.on_hello(HelloSentence{replayed}).kind, HelloKind::kNew);
  EXPECT_EQ(bridge.on_hello(HelloSentence{nv}).kind, HelloKind::kNew);
  Authenticator session(session_key(k, nv, nb)), replayed_session(session_key(k, replayed, nonce_of(8)));
  EXPECT_EQ(parse_with(bridge, line_of(nav(0), &replayed_session)).error, ParseError::kBadTag);  // its old run's
  EXPECT_TRUE(parse_with(bridge, line_of(nav(0), &session)).ok());
  EXPECT_EQ(bridge.vehicle_nonce(), nv);
  EXPECT_EQ(bridge.on_hello(HelloSentence{replayed}).kind, HelloKind::kForeign);
  // However many hellos are replayed, only the last kMaxCandidates are kept.
  BridgeHandshake flooded(k, nb);
  flooded.on_hello(HelloSentence{nv});
  for (std::uint8_t i = 10; i < 10 + BridgeHandshake::kMaxCandidates; ++i) flooded.on_hello(HelloSentence{nonce_of(i)});
  EXPECT_EQ(parse_with(flooded, line_of(nav(0), &session)).error, ParseError::kBadTag);
  EXPECT_EQ(flooded.on_hello(HelloSentence{nv}).kind, HelloKind::kNew);  // the vehicle's next hello
  EXPECT_TRUE(parse_with(flooded, line_of(nav(0), &session)).ok());
}

TEST(VehicleHandshake, AReplayedAnswerWithAForeignNonceIsIgnored) {
  const LinkKey k = key();
  const Nonce nv = nonce_of(1), nb = nonce_of(2);
  VehicleHandshake vehicle(k, nv);
  Authenticator link_auth(k), session(session_key(k, nv, nb)), other_run(session_key(k, nonce_of(5), nonce_of(6)));
  EXPECT_EQ(line_of(vehicle.hello(), &vehicle.link_auth()), line_of(HelloSentence{nv}, &link_auth));
  // Before the answer no demand is taken, whatever its tag.
  EXPECT_EQ(parse_with(vehicle, line_of(DemandSentence{0, 0, 0.1, false}, &link_auth)).error, ParseError::kBadTag);
  EXPECT_EQ(parse_with(vehicle, line_of(DemandSentence{0, 0, 0.1, false}, &other_run)).error, ParseError::kBadTag);
  // Another run's answer (its vehicle's nonce), correctly tagged under the link's key: ignored.
  const ParseResult replayed = parse_with(vehicle, line_of(HelloAnswerSentence{nonce_of(5), nonce_of(6)}, &link_auth));
  ASSERT_TRUE(replayed.ok()) << replayed.detail;
  EXPECT_EQ(vehicle.on_answer(std::get<HelloAnswerSentence>(*replayed.sentence)), AnswerKind::kForeign);
  EXPECT_FALSE(vehicle.established());
  EXPECT_EQ(vehicle.foreign_answers(), 1u);
  // This run's answer: the session starts.
  EXPECT_EQ(vehicle.on_answer(HelloAnswerSentence{nv, nb}), AnswerKind::kEstablished);
  ASSERT_TRUE(vehicle.established());
  EXPECT_EQ(vehicle.on_answer(HelloAnswerSentence{nv, nb}), AnswerKind::kRepeat);
  // Once it runs, an answer with this nonce and another bridge's is not this run's either.
  EXPECT_EQ(vehicle.on_answer(HelloAnswerSentence{nv, nonce_of(3)}), AnswerKind::kForeign);
  EXPECT_EQ(vehicle.bridge_nonce(), nb);
  // The session's demands are taken; the link key's and another run's are bad tags.
  EXPECT_TRUE(parse_with(vehicle, line_of(DemandSentence{0, 0, 0.1, false}, &session)).ok());
  EXPECT_EQ(parse_with(vehicle, line_of(DemandSentence{0, 0, 0.1, false}, &link_auth)).error, ParseError::kBadTag);
  EXPECT_EQ(parse_with(vehicle, line_of(DemandSentence{0, 0, 0.1, false}, &other_run)).error, ParseError::kBadTag);
  // The vehicle's tick sentences, tagged under its session key, are what the bridge takes.
  BridgeHandshake bridge(k, nb);
  bridge.on_hello(vehicle.hello());
  EXPECT_TRUE(parse_with(bridge, line_of(nav(0), vehicle.session_auth())).ok());
}

TEST(LinkSession, ARecordingOfAnotherRunIsRefusedInBothDirections) {
  // Two runs with the same key, each its own nonces: every line of run A, read by run B's ends, is
  // refused (the hello and answer are read, and the ends' rules above deal with them).
  const LinkKey k = key();
  auto run = [&](const Nonce& nv, const Nonce& nb) {
    Authenticator s(session_key(k, nv, nb));
    return line_of(nav(3), &s) + "\r\n" + line_of(DemandSentence{3, 1.5, 0.2, false}, &s) + "\r\n";
  };
  const Nonce nv_a = random_nonce(), nb_a = random_nonce(), nv_b = random_nonce(), nb_b = random_nonce();
  BridgeHandshake bridge_b(k, nb_b);
  VehicleHandshake vehicle_b(k, nv_b);
  bridge_b.on_hello(vehicle_b.hello());
  ASSERT_EQ(vehicle_b.on_answer(HelloAnswerSentence{nv_b, nb_b}), AnswerKind::kEstablished);
  SentenceReader at_bridge(512, bridge_b), at_vehicle(512, vehicle_b);
  for (const auto& r : at_bridge.feed(run(nv_a, nb_a), false)) EXPECT_EQ(r.error, ParseError::kBadTag) << r.detail;
  for (const auto& r : at_vehicle.feed(run(nv_a, nb_a), false)) EXPECT_EQ(r.error, ParseError::kBadTag) << r.detail;
  for (const auto& r : at_vehicle.feed(run(nv_b, nb_b), false)) EXPECT_TRUE(r.sentence) << r.detail;
  EXPECT_TRUE(at_bridge.authenticates());
}

TEST(BridgeLogicHandshake, HellosAreAnsweredRateLimitedAndAForeignOneIsSaid) {
  auv::bridge::BridgeParams p;
  p.ticks = 10;
  auv::bridge::BridgeLogic b(p);
  HelloOutcome h;
  h.kind = HelloKind::kNew;
  h.vehicle_nonce = nonce_of(1);
  h.answer = HelloAnswerSentence{nonce_of(1), nonce_of(2)};
  auto a = b.on_hello(h, 1.0);
  ASSERT_TRUE(a.hello_answer);
  EXPECT_EQ(a.hello_answer->bridge_nonce, nonce_of(2));
  EXPECT_FALSE(b.heard_vehicle());  // a hello is no sign of life
  h.kind = HelloKind::kRepeat;
  EXPECT_FALSE(b.on_hello(h, 1.05).hello_answer);  // a replay flood gets one answer per 0.1 s
  EXPECT_TRUE(b.on_hello(h, 1.2).hello_answer);
  HelloOutcome foreign;
  foreign.kind = HelloKind::kForeign;
  foreign.vehicle_nonce = nonce_of(9);
  b.session_started(nonce_of(1), nonce_of(2));
  a = b.on_hello(foreign, 2.0);
  EXPECT_FALSE(a.hello_answer);
  auto notes = b.notes(a);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0].code, "foreign_hello");
  EXPECT_FALSE(auv::bridge::BridgeLogic::log_only(notes[0]));  // an event
  EXPECT_NE(notes[0].text.find("another run's"), std::string::npos) << notes[0].text;
  notes = b.notes(b.on_hello(foreign, 2.5));  // the same nonce again: logged, not another event
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_TRUE(auv::bridge::BridgeLogic::log_only(notes[0]));
  EXPECT_EQ(b.foreign_hellos(), 2u);
  EXPECT_EQ(b.hellos(), 5u);
  EXPECT_NE(b.summary("auv_bridge", 0, 0, "none").find("foreign_hello 2"), std::string::npos);
  // A hello on a link without a key (no handshake) is an unexpected sentence.
  EXPECT_TRUE(b.on_sentence(HelloSentence{nonce_of(1)}, 3.0).unexpected_sentence);
  EXPECT_TRUE(b.on_sentence(HelloAnswerSentence{}, 3.0).unexpected_sentence);
}

TEST(BridgeLogicHandshake, RefusedTagsAreSaidAtMostEveryPeriod) {
  auv::bridge::BridgeParams p;
  p.ticks = 10;
  auv::bridge::BridgeLogic b(p);
  EXPECT_EQ(b.on_refused_tags(0, 1.0).refused_tags, 0u);
  auto a = b.on_refused_tags(2, 1.0);
  EXPECT_EQ(a.refused_tags, 2u);
  const auto notes = b.notes(a);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0].code, "bad_tag");
  EXPECT_FALSE(auv::bridge::BridgeLogic::log_only(notes[0]));
  EXPECT_EQ(b.on_refused_tags(50, 5.0).refused_tags, 0u);  // within the period
  EXPECT_EQ(b.on_refused_tags(50, 1.0 + auv::bridge::kRefusedTagsNotePeriodS).refused_tags, 48u);
}

// Authentication of the vehicle link: the HMAC-SHA256 tag of docs/vehicle-protocol.md (its test
// vector), tagged framing, untagged and wrongly tagged lines, and the key file's checks.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "auv/common/config_reader.hpp"
#include "line_assembler.hpp"
#include "link_auth.hpp"
#include "link_config.hpp"
#include "vehicle_protocol.hpp"

using namespace auv::link;

namespace {

// The test vector of docs/vehicle-protocol.md ("Authentication"), checked there with
//   printf '%s' "$SENTENCE" | openssl dgst -sha256 -mac HMAC -macopt hexkey:$KEY
const char* kKeyHex = "000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f";
const char* kNavLine =
    "$PAUVN,42,21,31.5,187.25,-0.10000000000000001,1.5,0.01,-0.002,0.00029999999999999997,"
    "0.0040000000000000001,0.20000000000000001,2*46";
const char* kNavTag = "DE7735D6B2B37E9307863BB5A5C1A3F6CA6C28BE77CB8359C66BB65D0F12065F";
const char* kDemandLine = "$PAUVR,42,21,0.087266462599716474,0*64";
const char* kDemandTag = "8641AF031A95F3DB1B7F476E8EB0D08755827900ACB0A7B263A6EA774129C236";

LinkKey key(const char* hex = kKeyHex) { return LinkKey::from_hex(hex); }

std::string tagged(const std::string& line, const std::string& tag) { return line + "*" + tag; }

ParseError error_with_key(const std::string& line, const LinkKey& k) {
  Authenticator auth(k);
  const ParseResult r = parse_sentence(line, 512, &auth);
  EXPECT_FALSE(r.ok()) << line;
  return r.error;
}

std::string write_key_file(const std::string& text, mode_t mode) {
  char name[] = "/tmp/auv_link_key_test_XXXXXX";
  const int fd = mkstemp(name);
  close(fd);
  std::ofstream(name) << text;
  chmod(name, mode);
  return name;
}

std::string key_file_error(const std::string& path) {
  try {
    load_link_key(path);
  } catch (const KeyFileError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(LinkAuth, DocumentedTestVector) {
  Authenticator auth(key());
  EXPECT_EQ(auth.tag_hex(kNavLine), kNavTag);
  EXPECT_EQ(auth.tag_hex(kDemandLine), kDemandTag);
  // The encoder writes exactly the documented tagged line.
  const ParseResult plain = parse_sentence(kNavLine, 512);
  ASSERT_TRUE(plain.ok()) << plain.detail;
  EXPECT_EQ(encode(*plain.sentence, &auth), tagged(kNavLine, kNavTag) + "\r\n");
}

TEST(LinkAuth, TaggedSentenceParsesWithItsKey) {
  Authenticator auth(key());
  ParseResult r = parse_sentence(tagged(kNavLine, kNavTag), 512, &auth);
  ASSERT_TRUE(r.ok()) << r.detail;
  EXPECT_TRUE(r.tagged);
  EXPECT_EQ(std::get<NavSentence>(*r.sentence).seq, 42u);
  std::string lower = kNavTag;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  EXPECT_TRUE(parse_sentence(tagged(kNavLine, lower), 512, &auth).ok());  // either case
}

TEST(LinkAuth, UntaggedSentenceIsUnauthenticatedWhenTheLinkHasAKey) {
  EXPECT_EQ(error_with_key(kNavLine, key()), ParseError::kUnauthenticated);
}

TEST(LinkAuth, WrongTagWrongKeyOrChangedSentenceIsABadTag) {
  const LinkKey k = key();
  std::string wrong = kNavTag;
  wrong[10] = wrong[10] == '0' ? '1' : '0';
  EXPECT_EQ(error_with_key(tagged(kNavLine, wrong), k), ParseError::kBadTag);
  EXPECT_EQ(error_with_key(tagged(kNavLine, kNavTag), key("ff0102030405060708090a0b0c0d0e0f")), ParseError::kBadTag);
  // A forged position with a correct checksum keeps the old tag: refused before any field is read.
  std::string body = std::string(kNavLine).substr(1, std::string(kNavLine).find('*') - 1);
  body.replace(body.find("31.5"), 4, "81.5");
  char sum[4];
  std::snprintf(sum, sizeof sum, "%02X", nmea_checksum(body));
  EXPECT_EQ(error_with_key(tagged("$" + body + "*" + sum, kNavTag), k), ParseError::kBadTag);
  // A tag that is not 64 hex digits, with or without a key.
  EXPECT_EQ(error_with_key(tagged(kNavLine, std::string(kNavTag).substr(1)), k), ParseError::kBadTag);
  EXPECT_EQ(error_with_key(tagged(kNavLine, std::string(kNavTag).replace(5, 1, "G")), k), ParseError::kBadTag);
  EXPECT_EQ(parse_sentence(tagged(kNavLine, "ABC"), 512).error, ParseError::kBadTag);
  EXPECT_EQ(error_with_key(std::string(kNavLine) + "*", k), ParseError::kBadTag);
}

TEST(LinkAuth, WithoutAKeyATagIsReadButNotChecked) {
  const ParseResult r = parse_sentence(tagged(kNavLine, std::string(64, '0')), 512);
  ASSERT_TRUE(r.ok()) << r.detail;
  EXPECT_TRUE(r.tagged);
  EXPECT_FALSE(parse_sentence(kNavLine, 512).tagged);
}

TEST(LinkAuth, EveryTaggedSentenceRoundTripsAndFitsTheLineLimit) {
  Authenticator auth(key());
  NavSentence n;
  n.seq = 18446744073709551615ull;
  n.stamp_s = -0.0;
  n.x_m = -1.2345678901234567e-300;
  n.y_m = -9999999.9999999981;
  n.psi_rad = -3.1415926535897931;
  n.rudder_rad = -1.5707963267948966;
  n.status = 7;
  for (const Sentence& s : {Sentence{n}, Sentence{ContactSentence{}}, Sentence{DemandSentence{}}}) {
    const std::string line = encode(s, &auth);
    EXPECT_LE(line.size() - 2, longest_valid_sentence(true));
    const ParseResult r = parse_sentence(line.substr(0, line.size() - 2), 512, &auth);
    ASSERT_TRUE(r.ok()) << line << ": " << r.detail;
    EXPECT_EQ(encode(*r.sentence, &auth), line);
  }
  EXPECT_EQ(longest_valid_sentence(true), longest_valid_sentence() + 65);
  EXPECT_LE(longest_valid_sentence(true), 512u);  // the shipped link files' max_line_length
}

TEST(LinkAuth, ReaderWithAKeyCountsUntaggedAndBadlyTaggedLines) {
  const LinkKey k = key();
  SentenceReader reader(512, &k);
  std::string wrong = kNavTag;
  wrong[0] = wrong[0] == 'D' ? 'E' : 'D';
  const std::string stream = tagged(kNavLine, kNavTag) + "\r\n" + kNavLine + "\r\n" + tagged(kNavLine, wrong) + "\r\n";
  const auto got = reader.feed(stream, false);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_TRUE(got[0].sentence);
  EXPECT_EQ(got[0].line, tagged(kNavLine, kNavTag));
  EXPECT_EQ(got[1].error, ParseError::kUnauthenticated);
  EXPECT_EQ(got[2].error, ParseError::kBadTag);
}

TEST(LinkKey, HexKeyOfAtLeastSixteenBytes) {
  EXPECT_EQ(key().bytes().size(), 32u);
  EXPECT_EQ(key().bytes()[31], 0x1f);
  EXPECT_THROW(LinkKey::from_hex("000102030405060708090a0b0c0d0e"), std::invalid_argument);     // 15 bytes
  EXPECT_THROW(LinkKey::from_hex("000102030405060708090a0b0c0d0e0f1"), std::invalid_argument);  // odd
  EXPECT_THROW(LinkKey::from_hex("000102030405060708090a0b0c0d0e0g"), std::invalid_argument);
  EXPECT_NO_THROW(LinkKey::from_hex("000102030405060708090A0B0C0D0E0F"));
}

TEST(LinkKeyFile, OwnerOnlyRegularFileIsRead) {
  const std::string path = write_key_file(std::string(kKeyHex) + "\n", 0600);
  EXPECT_EQ(load_link_key(path).bytes(), key().bytes());
  chmod(path.c_str(), 0400);
  EXPECT_EQ(key_file_error(path), "(accepted)");
  std::remove(path.c_str());
}

TEST(LinkKeyFile, ReadableByOthersIsRefusedNamingTheFileAndItsMode) {
  const std::string path = write_key_file(kKeyHex, 0644);
  const std::string e = key_file_error(path);
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("mode 0644"), std::string::npos) << e;
  chmod(path.c_str(), 0640);
  EXPECT_NE(key_file_error(path).find("mode 0640"), std::string::npos);
  chmod(path.c_str(), 0620);  // others could replace it: as bad
  EXPECT_NE(key_file_error(path).find("mode 0620"), std::string::npos);
  std::remove(path.c_str());
}

TEST(LinkKeyFile, MissingShortOrNotAFileIsRefused) {
  EXPECT_NE(key_file_error("/nonexistent/link.key").find("/nonexistent/link.key"), std::string::npos);
  const std::string path = write_key_file("0011223344", 0600);
  EXPECT_NE(key_file_error(path).find("is not a key"), std::string::npos);
  std::remove(path.c_str());
  char dir[] = "/tmp/auv_link_key_dir_XXXXXX";
  ASSERT_TRUE(mkdtemp(dir));
  chmod(dir, 0700);
  EXPECT_NE(key_file_error(dir).find("not a regular file"), std::string::npos);
  rmdir(dir);
}

TEST(LinkConfig, AuthSectionNamesTheKeyFileRelativeToTheLinkFile) {
  char dir[] = "/tmp/auv_link_auth_XXXXXX";
  ASSERT_TRUE(mkdtemp(dir));
  const std::string link = std::string(dir) + "/link.yaml";
  const std::string head =
      "link:\n  transport: udp\n  silence_timeout_s: 1.5\n  demand_lead_s: 0.02\n"
      "  udp:\n    bridge: {host: 127.0.0.1, port: 10110}\n    vehicle: {host: 127.0.0.1, port: 10111}\n";
  // Every path key must name a readable file (the key's own checks, mode and length, come when it
  // is read).
  std::ofstream(link) << head << "  max_line_length: 512\n  auth: {key_file: link.key}\n";
  try {
    load_link_config(link);
    ADD_FAILURE() << "a key file that does not exist was accepted";
  } catch (const auv::ConfigError& e) {
    EXPECT_EQ(e.key_path(), "link.auth.key_file");
    EXPECT_NE(e.reason().find("no such file"), std::string::npos) << e.what();
  }
  std::ofstream(std::string(dir) + "/link.key") << "0123456789abcdef0123456789abcdef";
  EXPECT_EQ(load_link_config(link).key_file, std::string(dir) + "/link.key");
  // A tagged sentence must fit the line limit.
  std::ofstream(link) << head << "  max_line_length: 300\n  auth: {key_file: link.key}\n";
  try {
    load_link_config(link);
    ADD_FAILURE() << "a line limit below the longest tagged sentence was accepted";
  } catch (const auv::ConfigError& e) {
    EXPECT_EQ(e.key_path(), "link.max_line_length");
  }
  std::ofstream(link) << head << "  max_line_length: 300\n";
  EXPECT_TRUE(load_link_config(link).key_file.empty());  // no auth section: no tags
  std::remove(link.c_str());
  std::remove((std::string(dir) + "/link.key").c_str());
  rmdir(dir);
}

// The link transports (UDP on loopback, a serial tty on a pseudo-terminal), the pump's queue and the
// pump under a flood, the strict link file, and the emulator's fault injection specs.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <pty.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <thread>

#include "auv/common/config_reader.hpp"
#include "fault_injection.hpp"
#include "link_config.hpp"
#include "link_pump.hpp"
#include "link_transport.hpp"

using namespace auv::link;
using namespace std::chrono_literals;

namespace {

const std::string kRepo = AUV_SOURCE_DIR;

// A UDP port free on 127.0.0.1 right now (the kernel picks it).
int free_udp_port() {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t n = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
  close(fd);
  return ntohs(a.sin_port);
}

ReadResult receive_within(Transport& t, std::chrono::milliseconds total) {
  const auto until = std::chrono::steady_clock::now() + total;
  ReadResult r;
  while (std::chrono::steady_clock::now() < until) {
    r = t.receive(50ms);
    if (r.status == ReadResult::Status::kData) return r;
  }
  return r;
}

template <typename F>
bool wait_until(F condition, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

std::string write_temp(const std::string& text) {
  char name[] = "/tmp/auv_link_test_XXXXXX";
  const int fd = mkstemp(name);
  close(fd);
  std::ofstream(name) << text;
  return name;
}

std::string config_error(const std::string& yaml) {
  const std::string path = write_temp(yaml);
  try {
    load_link_config(path);
  } catch (const auv::ConfigError& e) {
    std::remove(path.c_str());
    return e.key_path();
  }
  std::remove(path.c_str());
  return "(accepted)";
}

const std::string kUdpHead =
    "link:\n  transport: udp\n  max_line_length: 512\n  silence_timeout_s: 1.5\n  demand_lead_s: 0.02\n";

}  // namespace

TEST(UdpTransport, CarriesDatagramsBothWaysOnLoopback) {
  const UdpEndpoint a{"127.0.0.1", free_udp_port()}, b{"127.0.0.1", free_udp_port()};
  UdpTransport bridge(a, b), vehicle(b, a);
  std::string err;
  ASSERT_TRUE(vehicle.send("$PAUVN,1*00\r\n$PAUVS,1*00\r\n", err)) << err;
  ReadResult r = receive_within(bridge, 2000ms);
  ASSERT_EQ(r.status, ReadResult::Status::kData);
  EXPECT_EQ(r.bytes, "$PAUVN,1*00\r\n$PAUVS,1*00\r\n");
  EXPECT_TRUE(r.packet_end);
  ASSERT_TRUE(bridge.send("$PAUVR,1*00\r\n", err)) << err;
  r = receive_within(vehicle, 2000ms);
  EXPECT_EQ(r.bytes, "$PAUVR,1*00\r\n");
}

TEST(UdpTransport, ReadsEveryWaitingDatagramInOneCallKeepingTheirBoundaries) {
  const UdpEndpoint a{"127.0.0.1", free_udp_port()}, b{"127.0.0.1", free_udp_port()};
  UdpTransport bridge(a, b), vehicle(b, a);
  EXPECT_GE(bridge.receive_buffer_bytes(), 212992);  // at least Linux's default
  std::string err;
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(vehicle.send("$D" + std::to_string(i) + "\r\n", err)) << err;
  std::string got;
  std::vector<std::size_t> sizes;
  const auto until = std::chrono::steady_clock::now() + 2s;
  while (sizes.size() < 5 && std::chrono::steady_clock::now() < until) {
    const ReadResult r = bridge.receive(50ms);
    if (r.status != ReadResult::Status::kData) continue;
    EXPECT_TRUE(r.packet_end);
    for_each_chunk(r, [&](std::string_view chunk, bool end) {
      EXPECT_TRUE(end);
      got += std::string(chunk) + "|";
      sizes.push_back(chunk.size());
    });
  }
  EXPECT_EQ(got, "$D0\r\n|$D1\r\n|$D2\r\n|$D3\r\n|$D4\r\n|");
}

// A datagram the kernel dropped on a full receive buffer is counted, not unknown: with a tiny buffer
// and nobody reading, every datagram of a burst is either read or in kernel_drops(). The kernel's
// count rides on the datagrams queued after the drops, so it is known once the next one is read.
TEST(UdpTransport, CountsTheDatagramsTheKernelDroppedOnAFullBuffer) {
  const UdpEndpoint a{"127.0.0.1", free_udp_port()}, b{"127.0.0.1", free_udp_port()};
  UdpTransport bridge(a, b, 4096), vehicle(b, a);
  std::string err;
  const int burst = 500;
  for (int i = 0; i < burst; ++i) ASSERT_TRUE(vehicle.send("$JUNK," + std::to_string(i) + "\r\n", err)) << err;
  const auto read_all = [&] {
    std::size_t n = 0;
    for (ReadResult r = receive_within(bridge, 2000ms); r.status == ReadResult::Status::kData; r = bridge.receive(50ms))
      n += r.datagram_sizes.size();
    return n;
  };
  const std::size_t read = read_all();
  EXPECT_GT(read, 0u);
  EXPECT_LT(read, static_cast<std::size_t>(burst)) << "a 4 KiB buffer holds far fewer datagrams";
  ASSERT_TRUE(vehicle.send("$AFTER\r\n", err)) << err;
  EXPECT_EQ(read_all(), 1u);
  EXPECT_EQ(read + bridge.kernel_drops(), static_cast<std::size_t>(burst));
  EXPECT_EQ(vehicle.kernel_drops(), 0u);
}

TEST(SentenceQueue, DropsLinesAlreadyWaitingAndTheOldestWhenFull) {
  SentenceQueue q(3);
  const NavSentence n{};
  q.push(n, "$A", 1.0);
  q.push(n, "$A", 1.1);  // a replay of a line still waiting says nothing new
  q.push(n, "$B", 1.2);
  q.push(n, "$C", 1.3);
  q.push(n, "$D", 1.4);  // full: $A goes
  EXPECT_EQ(q.duplicates(), 1u);
  EXPECT_EQ(q.overflowed(), 1u);
  const auto got = q.take();
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].time_s, 1.2);
  EXPECT_EQ(got[2].time_s, 1.4);
  q.push(n, "$A", 2.0);  // taken lines may come again
  EXPECT_EQ(q.take().size(), 1u);
}

TEST(LinkPump, JunkFloodIsCountedWhereItIsReadAndTheVehicleSentencesAllGetThrough) {
  // 20 000 junk datagrams with 50 valid sentences among them, as fast as this thread can send: every
  // valid sentence is handed over, every junk line counted by class, none of it queued.
  const UdpEndpoint a{"127.0.0.1", free_udp_port()}, b{"127.0.0.1", free_udp_port()};
  UdpTransport bridge(a, b), vehicle(b, a);
  const LinkKey key = LinkKey::from_hex("000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f");
  // The handshake first: the vehicle's hello, then its sentences under the session key.
  const Nonce nv = random_nonce(), nb = random_nonce();
  Authenticator link_signer(key), signer(session_key(key, nv, nb));
  std::atomic<int> notified{0};
  LinkPump pump(
      bridge, 512, &key, [&] { ++notified; }, "test", nb);
  std::string err;
  ASSERT_TRUE(vehicle.send(encode(HelloSentence{nv}, &link_signer), err)) << err;
  std::size_t valid_sent = 0;
  for (std::uint64_t i = 0; i < 20000; ++i) {
    if (i % 400 == 0) {
      NavSentence n;
      n.seq = valid_sent++;
      ASSERT_TRUE(vehicle.send(encode(n, &signer), err)) << err;
    }
    vehicle.send(auv::emulator::junk_datagram(i), err);
  }
  std::vector<Input> got;
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (got.size() < valid_sent + 1 && std::chrono::steady_clock::now() < until) {
    for (auto& in : pump.take()) got.push_back(std::move(in));
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_EQ(got.size(), valid_sent + 1);
  ASSERT_TRUE(got.front().hello);  // answered by the main loop (the pump only reads)
  EXPECT_EQ(got.front().hello->answer->bridge_nonce, nb);
  got.erase(got.begin());
  EXPECT_EQ(pump.session_key()->bytes(), session_key(key, nv, nb).bytes());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(std::get<NavSentence>(got[i].sentence).seq, i);
  EXPECT_TRUE(wait_until([&] { return pump.datagrams() >= 20000 + valid_sent; }, 10s));
  EXPECT_EQ(pump.dropped().total(), 20000u);
  EXPECT_EQ(pump.dropped()[ParseError::kUnauthenticated], 20000u * 4 / 8);  // classes 0 3 4 5 7 are well framed
  EXPECT_EQ(pump.dropped()[ParseError::kBadTag], 20000u / 8);
  EXPECT_EQ(pump.overflowed(), 0u);
  EXPECT_GT(notified.load(), 0);
}

TEST(UdpTransport, TimesOutQuietlyAndSurvivesAPeerThatIsNotThere) {
  const UdpEndpoint a{"127.0.0.1", free_udp_port()}, nobody{"127.0.0.1", free_udp_port()};
  UdpTransport t(a, nobody);
  std::string err;
  for (int i = 0; i < 3; ++i) t.send("$PAUVR,1*00\r\n", err);  // ICMP port unreachable comes back
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 3; ++i) EXPECT_NE(t.receive(30ms).status, ReadResult::Status::kData);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 2s);
}

TEST(UdpTransport, BusyPortIsAnErrorThatSaysSo) {
  const UdpEndpoint a{"127.0.0.1", free_udp_port()}, b{"127.0.0.1", free_udp_port()};
  UdpTransport first(a, b);
  try {
    UdpTransport second(a, b);
    FAIL() << "bound the same port twice";
  } catch (const LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot bind"), std::string::npos) << e.what();
  }
}

TEST(SerialTransport, RawBytesBothWaysOnAPseudoTerminal) {
  int master = -1, slave = -1;
  char name[128];
  ASSERT_EQ(openpty(&master, &slave, name, nullptr, nullptr), 0);
  SerialTransport t(name, 115200);
  // CR LF must arrive as sent: a cooked tty would turn CR into LF or echo the line back.
  const std::string line = "$PAUVN,1*00\r\n";
  ASSERT_EQ(write(master, line.data(), line.size()), static_cast<ssize_t>(line.size()));
  std::string got;
  const auto until = std::chrono::steady_clock::now() + 2s;
  while (got.size() < line.size() && std::chrono::steady_clock::now() < until) {
    const ReadResult r = t.receive(50ms);
    if (r.status == ReadResult::Status::kData) got += r.bytes;
    EXPECT_FALSE(r.packet_end);
  }
  EXPECT_EQ(got, line);
  std::string err;
  ASSERT_TRUE(t.send("$PAUVR,1*00\r\n", err)) << err;
  pollfd p{master, POLLIN, 0};
  ASSERT_EQ(poll(&p, 1, 2000), 1);
  char buf[64];
  const ssize_t n = read(master, buf, sizeof buf);
  EXPECT_EQ(std::string(buf, static_cast<std::size_t>(n)), "$PAUVR,1*00\r\n");
  // No echo: nothing more comes back to the transport.
  EXPECT_NE(t.receive(50ms).status, ReadResult::Status::kData);
  close(slave);
  close(master);
}

TEST(SerialTransport, MissingDeviceOrNotATtyIsAnErrorThatSaysSo) {
  EXPECT_THROW(SerialTransport("/nonexistent/tty", 115200), LinkError);
  const std::string file = write_temp("not a tty");
  EXPECT_THROW(SerialTransport(file, 115200), LinkError);
  std::remove(file.c_str());
}

TEST(LinkConfig, ShippedFilesLoad) {
  const LinkConfig udp = load_link_config(kRepo + "/config/bridge/udp.yaml");
  EXPECT_EQ(udp.transport, TransportKind::kUdp);
  EXPECT_EQ(udp.udp_bridge.host, "127.0.0.1");  // loopback by default: nothing leaves this machine
  EXPECT_EQ(udp.udp_vehicle.host, "127.0.0.1");
  EXPECT_NE(udp.udp_bridge.port, udp.udp_vehicle.port);
  const LinkConfig serial = load_link_config(kRepo + "/config/bridge/serial.yaml");
  EXPECT_EQ(serial.transport, TransportKind::kSerial);
  EXPECT_EQ(serial.baud, 115200);
  EXPECT_EQ(resolve_link_path("udp"), kRepo + "/config/bridge/udp.yaml");
  EXPECT_THROW(resolve_link_path("no_such_link"), auv::ConfigError);
  EXPECT_NE(example_link_yaml().find("transport: udp"), std::string::npos);
}

TEST(LinkConfig, BadValuesNameTheirKey) {
  const std::string udp =
      "  udp:\n    bridge: {host: 127.0.0.1, port: 10110}\n    vehicle: {host: 127.0.0.1, port: 10111}\n";
  EXPECT_EQ(config_error(kUdpHead + udp), "(accepted)");
  std::string t = kUdpHead + udp;
  EXPECT_EQ(config_error(std::string(t).replace(t.find("udp\n"), 3, "tcp")), "link.transport");
  EXPECT_EQ(config_error(std::string(t).replace(t.find("512"), 3, "100")),
            "link.max_line_length");  // below the longest sentence
  EXPECT_EQ(config_error(std::string(t).replace(t.find("1.5"), 3, "nan")), "link.silence_timeout_s");
  EXPECT_EQ(config_error(std::string(t).replace(t.find("10110"), 5, "70000")), "link.udp.bridge.port");
  EXPECT_EQ(config_error(std::string(t).replace(t.find("127.0.0.1"), 9, "localhost")), "link.udp.bridge.host");
  EXPECT_EQ(config_error(t + "  serial: {baud: 9600, bridge_device: a, vehicle_device: b}\n"),
            "link.serial");  // not this transport
  EXPECT_EQ(config_error(kUdpHead), "link.udp");
  const std::string serial =
      "link:\n  transport: serial\n  max_line_length: 512\n  silence_timeout_s: 1.5\n  demand_lead_s: 0.02\n"
      "  serial: {baud: 12345, bridge_device: a, vehicle_device: b}\n";
  EXPECT_EQ(config_error(serial), "link.serial.baud");
}

TEST(LinkConfig, AUdpLinkOffTheLoopbackRequiresAKey) {
  LinkConfig link = load_link_config(kRepo + "/config/bridge/udp.yaml");
  EXPECT_EQ(missing_key_problem(link), "");  // the shipped one: 127.0.0.1 at both ends
  link.udp_vehicle.host = "192.168.1.20";    // the vehicle's computer on a network
  const std::string problem = missing_key_problem(link);
  EXPECT_NE(problem.find("reaches 192.168.1.20, off this host's loopback, with no key"), std::string::npos) << problem;
  link.key_file = "link.key";
  EXPECT_EQ(missing_key_problem(link), "");
  LinkConfig serial = load_link_config(kRepo + "/config/bridge/serial.yaml");
  EXPECT_EQ(missing_key_problem(serial), "");  // a cable between the two ends
}

TEST(LinkConfig, SequenceWindowAndPlausibilityLimitsAreReadStrictly) {
  const LinkConfig udp = load_link_config(kRepo + "/config/bridge/udp.yaml");
  const PlausibilityLimits defaults;
  EXPECT_EQ(udp.seq_window_ahead, 3u);
  // The shipped file states the defaults (the NPS AUV's), so both say the same.
  EXPECT_DOUBLE_EQ(udp.plausibility.max_water_speed_mps, defaults.max_water_speed_mps);
  EXPECT_DOUBLE_EQ(udp.plausibility.max_current_mps, defaults.max_current_mps);
  EXPECT_DOUBLE_EQ(udp.plausibility.jump_refill_s, defaults.jump_refill_s);
  EXPECT_DOUBLE_EQ(udp.plausibility.max_position_jump_m, defaults.max_position_jump_m);
  EXPECT_DOUBLE_EQ(udp.plausibility.max_turn_rate_radps, defaults.max_turn_rate_radps);
  EXPECT_DOUBLE_EQ(udp.plausibility.max_rudder_rate_radps, defaults.max_rudder_rate_radps);
  const std::string udp_ends =
      "  udp:\n    bridge: {host: 127.0.0.1, port: 10110}\n    vehicle: {host: 127.0.0.1, port: 10111}\n";
  EXPECT_EQ(config_error(kUdpHead + "  seq_window_ahead: 0\n" + udp_ends), "link.seq_window_ahead");
  EXPECT_EQ(config_error(kUdpHead + "  seq_window_ahead: 1000\n" + udp_ends), "link.seq_window_ahead");
  EXPECT_EQ(config_error(kUdpHead + "  plausibility: {max_turn_rate_deg_per_s: 20}\n" + udp_ends), "(accepted)");
  EXPECT_EQ(config_error(kUdpHead + "  plausibility: {max_water_speed_mps: -1}\n" + udp_ends),
            "link.plausibility.max_water_speed_mps");
  EXPECT_EQ(config_error(kUdpHead + "  plausibility: {max_position_jump_m: .nan}\n" + udp_ends),
            "link.plausibility.max_position_jump_m");
  EXPECT_EQ(config_error(kUdpHead + "  plausibility: {max_speed: 3}\n" + udp_ends), "link.plausibility.max_speed");
}

TEST(FaultInjection, SpecsAreReadStrictly) {
  const auto attacks = auv::emulator::parse_attacks("future@40,replay@100");
  ASSERT_EQ(attacks.size(), 2u);
  EXPECT_EQ(attacks[0].kind, auv::emulator::AttackKind::kFuture);
  EXPECT_EQ(attacks[1].tick, 100u);
  EXPECT_THROW(auv::emulator::parse_attacks("future"), std::invalid_argument);
  EXPECT_THROW(auv::emulator::parse_attacks("nonsense@3"), std::invalid_argument);
  EXPECT_THROW(auv::emulator::parse_attacks("past@-3"), std::invalid_argument);
  const auto f = auv::emulator::parse_flood("50000:10@5");
  EXPECT_EQ(f.rate_per_s, 50000);
  EXPECT_EQ(f.seconds, 10);
  EXPECT_EQ(f.tick, 5u);
  EXPECT_THROW(auv::emulator::parse_flood("50000@5"), std::invalid_argument);
  EXPECT_THROW(auv::emulator::parse_flood("0:10@5"), std::invalid_argument);
}

TEST(FaultInjection, RecordingsAreReadBackByPhaseAndDirection) {
  const std::string text = auv::emulator::recording_entry("hello", true, "$PAUVH,00*00") +
                           auv::emulator::recording_entry("0", true, "$PAUVN,0,0*00") +
                           auv::emulator::recording_entry("0", false, "$PAUVR,0,0,0,0*00") + "\n";
  EXPECT_EQ(text.substr(0, text.find('\n')), "hello tx $PAUVH,00*00");
  const auv::emulator::RecordedLines r = auv::emulator::parse_recording(text);
  EXPECT_EQ(r.size(), 3u);
  EXPECT_EQ(r.sent.at("hello"), std::vector<std::string>{"$PAUVH,00*00"});
  EXPECT_EQ(r.received.at("0"), std::vector<std::string>{"$PAUVR,0,0,0,0*00"});
  EXPECT_THROW(auv::emulator::parse_recording("later tx $PAUVN\n"), std::invalid_argument);
  EXPECT_THROW(auv::emulator::parse_recording("3 up $PAUVN\n"), std::invalid_argument);
  EXPECT_THROW(auv::emulator::parse_recording("3 tx\n"), std::invalid_argument);
}

TEST(FaultInjection, AttackLinesAreWhatTheyClaim) {
  NavSentence n;
  n.seq = 40;
  n.stamp_s = 20;
  n.x_m = 10;
  n.u_mps = 1.5;
  Authenticator other(LinkKey::from_hex("5a5a5a5a5a5a5a5a5a5a5a5a5a5a5a5a"));
  auto parsed = [](const std::string& lines) {
    const ParseResult r = parse_sentence(lines.substr(0, lines.find('\r')), 512);
    EXPECT_TRUE(r.ok()) << lines << r.detail;
    return std::get<NavSentence>(*r.sentence);
  };
  using auv::emulator::AttackKind;
  EXPECT_EQ(parsed(auv::emulator::attack_lines(AttackKind::kFuture, n, "", "", nullptr, other)).seq, 1000040u);
  EXPECT_EQ(parsed(auv::emulator::attack_lines(AttackKind::kPast, n, "", "", nullptr, other)).seq, 30u);
  const std::string forged = auv::emulator::attack_lines(AttackKind::kForged, n, "", "", nullptr, other);
  EXPECT_EQ(parsed(forged).seq, 41u);
  EXPECT_EQ(parsed(forged).x_m, 510.0);
  EXPECT_EQ(std::count(forged.begin(), forged.end(), '*'), 1);  // untagged
  const std::string badtag = auv::emulator::attack_lines(AttackKind::kBadTag, n, "", "", nullptr, other);
  EXPECT_EQ(std::count(badtag.begin(), badtag.end(), '*'), 2);  // tagged (under another key)
  EXPECT_EQ(auv::emulator::attack_lines(AttackKind::kReplay, n, "now\r\n", "then\r\n", nullptr, other),
            "then\r\nnow\r\n");
  // The flood's junk never parses as a sentence of the mission: every line is malformed or of a far tick.
  for (std::uint64_t i = 0; i < 64; ++i) {
    const std::string j = auv::emulator::junk_datagram(i);
    const std::size_t end = j.find('\r');
    const ParseResult r = parse_sentence(end == std::string::npos ? j : j.substr(0, end), 512);
    if (r.ok()) {
      EXPECT_TRUE(is_tick_sentence(*r.sentence)) << j;
      EXPECT_GE(tick_seq(*r.sentence), 1000000000u) << j;
    }
  }
}

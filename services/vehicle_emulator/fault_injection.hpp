// Fault injection of auv_vehicle_emulator, for the tests of auv_bridge's link: sentences an attacker
// (or a confused vehicle) could put on the link at a given tick, and a flood of junk. It models
// what reaches the bridge from the vehicle's address, which is all a spoofer of that address can
// do. Pure: the emulator sends what these functions return.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "link_auth.hpp"
#include "vehicle_protocol.hpp"

namespace auv::emulator {

enum class AttackKind {
  kFuture,  // a $PAUVN of seq k + 1000000 (tagged when the vehicle has a key: a sequence fault)
  kPast,    // a $PAUVN of seq k - 10 with the state of tick k (tagged when the vehicle has a key)
  kForged,  // a $PAUVN of seq k + 1, 500 m north of the vehicle, untagged: an outsider without the key
  kBadTag,  // the same forgery with a tag made under another key
  kReplay,  // the vehicle's own lines of tick k - 5, and of tick k, sent again byte for byte
  kGlitch,  // the vehicle's own navigation of tick k is 500 m north of the truth (a bad fix), tagged
  kHijack,  // the vehicle flies a forger's demand for tick k: 25 deg the other way from the bridge's
            // (a $PAUVR that reached the vehicle first; without a key nothing tells the two apart)
};
const char* to_string(AttackKind k);

struct Attack {
  AttackKind kind;
  std::uint64_t tick;  // sent right after the vehicle's own sentences of this tick
};
// "future@40,replay@100": throws std::invalid_argument naming the item it cannot read.
std::vector<Attack> parse_attacks(const std::string& spec);
constexpr double kHijackDemandDeg = 25.0;
// The demand the vehicle flies at tick k: the bridge's, or (hijack at k) the forger's.
double hijacked_demand(const std::vector<Attack>& attacks, std::uint64_t k, double delta_rad);

struct FloodSpec {
  double rate_per_s = 0;   // datagrams per second
  double seconds = 0;      // how long
  std::uint64_t tick = 0;  // starts when the vehicle sends this tick
};
// "50000:10@5": 50 000 datagrams/s for 10 s from tick 5. Throws std::invalid_argument.
FloodSpec parse_flood(const std::string& spec);

constexpr double kForgedOffset_m = 500.0;  // in range for the protocol, far out of reach in a tick

// The lines (CR LF terminated) an attack of this kind sends at tick k. nav_k: the vehicle's true
// navigation of tick k; sent_k, sent_k_minus_5: the vehicle's own lines of those ticks (replay);
// auth: the vehicle's key (null without); other_key: a key that is not the link's (bad tag).
std::string attack_lines(AttackKind kind, const link::NavSentence& nav_k, const std::string& sent_k,
                         const std::string& sent_k_minus_5, link::Authenticator* auth, link::Authenticator& other_key);

// --record-lines FILE / --replay-lines FILE: the lines of one run as an eavesdropper on the link
// records them, to be sent again in another run with the same key. One entry a line:
// "<phase> <direction> <line>", phase "hello" (the handshake, before tick 0) or the tick in hand
// (decimal), direction "tx" (vehicle -> bridge) or "rx" (bridge -> vehicle); each distinct line once
// per phase.
constexpr const char* kHelloPhase = "hello";
std::string recording_entry(const std::string& phase, bool sent, std::string_view line);
struct RecordedLines {
  std::map<std::string, std::vector<std::string>> sent, received;  // by phase, each without CR LF
  std::size_t size() const;
};
// Throws std::invalid_argument naming the entry (its line number) it cannot read.
RecordedLines parse_recording(const std::string& text);

// The i-th datagram of a flood: one junk line, cycling through malformed lines of every class,
// well-formed lines of a far-future tick (valid checksum) and lines with a made-up tag.
std::string junk_datagram(std::uint64_t i);

}  // namespace auv::emulator

// The link configuration shared by auv_bridge and auv_vehicle_emulator (config/bridge/*.yaml):
// which transport, both ends of it, the line limit, the timeouts, the sequence window, the
// plausibility limits and the optional key. Read strictly.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "auv/common/cli.hpp"
#include "link_auth.hpp"
#include "plausibility.hpp"

namespace auv::link {

enum class TransportKind { kUdp, kSerial };
// Which end of the link a program is: the bridge, or the vehicle (the emulator).
enum class LinkSide { kBridge, kVehicle };

struct UdpEndpoint {
  std::string host;  // IPv4 address, dotted
  int port = 0;
};

struct LinkConfig {
  std::string file;
  TransportKind transport = TransportKind::kUdp;
  std::size_t max_line_length = 512;          // [bytes] without CR LF
  double silence_timeout_s = 1.5;             // no valid sentence for this long: link lost
  double demand_lead_s = 0.02;                // realtime: the demand leaves this long before the vehicle's next tick
  std::uint64_t seq_window_ahead = 3;         // [ticks] a sentence this far ahead of the tick in hand is still taken
  PlausibilityLimits plausibility;            // what the vehicle can reach in one period
  std::string key_file;                       // authentication: the pre-shared key's file; empty: no tags
  UdpEndpoint udp_bridge, udp_vehicle;        // UDP: each end binds its own and sends to the other
  int baud = 115200;                          // serial: both ends
  std::string bridge_device, vehicle_device;  // serial: the tty of each end

  // A description of this side's end for logs: "udp 127.0.0.1:10110 -> 127.0.0.1:10111".
  std::string describe(LinkSide side) const;
};

// A link file given by name ("udp": config/bridge/udp.yaml of the repository) or by path.
// Throws ConfigError when there is none.
std::string resolve_link_path(const std::string& name_or_path);

// Throws ConfigError (file, key, reason) on the first problem, unknown keys included.
LinkConfig load_link_config(const std::string& path);

// The link key file cannot be used: it names the file and the reason.
class KeyFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads the pre-shared key: hex digits (at least 32, i.e. 16 bytes), whitespace around them
// ignored. Refuses anything but a regular file that only its owner can read or write (mode 0600 or
// 0400: a key others can read authenticates them too).
LinkKey load_link_key(const std::string& path);

// The link file of --link (a name in config/bridge/ or a path; default udp), with --device over the
// serial device of this end (side kBridge: bridge_device, else vehicle_device). On a bad file it prints
// why and exits with kExitConfigError; --device on a UDP link is a usage error.
LinkConfig load_link_or_exit(const CommandLine& cli, LinkSide side, const std::string& program);

// Why this link must carry a key and has none ("" when it is fine): a UDP link with an end off
// the loopback network (127.0.0.0/8) is open to anyone on that network, who could then steer the
// vehicle. A serial link is a cable between the two ends: no key is required there.
std::string missing_key_problem(const LinkConfig& link);

// The key of this program's end: --key FILE (cli) over link.auth.key_file, loaded; none when neither
// names one. On a key file it cannot use, or none where missing_key_problem() says one is needed,
// it prints why and exits with kExitConfigError, before any DDS entity or the link exists.
std::optional<LinkKey> load_key_or_exit(const CommandLine& cli, LinkConfig& link, const std::string& program);

// The shipped, annotated link files (config/bridge/udp.yaml, serial.yaml), for --example.
std::string example_link_yaml();

// Baud rates the serial transport can set (termios).
bool supported_baud(long baud);

}  // namespace auv::link

#include "link_config.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "auv/common/config_dir.hpp"
#include "auv/common/config_reader.hpp"
#include "vehicle_protocol.hpp"

namespace auv::link {
namespace udp_yaml {
#include "link_udp_example.inc"  // generated from config/bridge/udp.yaml
}
namespace serial_yaml {
#include "link_serial_example.inc"  // generated from config/bridge/serial.yaml
}

namespace {

constexpr long kBauds[] = {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600};

UdpEndpoint read_endpoint(const ConfigSection& s) {
  UdpEndpoint e;
  e.host = s.text("host");
  in_addr a{};
  if (inet_pton(AF_INET, e.host.c_str(), &a) != 1)
    s.fail("host", "expected an IPv4 address such as 127.0.0.1, got '" + e.host + "'");
  e.port = static_cast<int>(s.integer("port", 1, 65535));
  return e;
}

}  // namespace

std::string resolve_link_path(const std::string& arg) {
  struct stat st {};
  if (stat(arg.c_str(), &st) == 0 && S_ISREG(st.st_mode)) return arg;
  if (arg.find('/') == std::string::npos && arg.find(".yaml") == std::string::npos) {
    std::string dir;
    try {
      dir = config_dir() + "/bridge";
    } catch (const ConfigDirError& e) {
      throw ConfigError(arg, "", std::string("no link file named '") + arg + "': " + e.what());
    }
    const std::string p = dir + "/" + arg + ".yaml";
    if (stat(p.c_str(), &st) == 0) return p;
    throw ConfigError(arg, "", "no link file named '" + arg + "' in config/bridge/ (" + dir + ")");
  }
  throw ConfigError(arg, "", "link file not found");
}

bool supported_baud(long baud) {
  for (long b : kBauds)
    if (b == baud) return true;
  return false;
}

LinkConfig load_link_config(const std::string& path) {
  ConfigFile file(path);
  const ConfigSection link = file.root().section("link");
  LinkConfig c;
  c.file = path;
  c.transport = link.choice("transport", {"udp", "serial"}) == "udp" ? TransportKind::kUdp : TransportKind::kSerial;
  c.max_line_length = static_cast<std::size_t>(
      link.integer("max_line_length", static_cast<std::int64_t>(longest_valid_sentence()), 65000));
  c.silence_timeout_s = link.number("silence_timeout_s", 0.05, 3600);
  c.demand_lead_s = link.number("demand_lead_s", 0, 10);
  c.seq_window_ahead = static_cast<std::uint64_t>(link.integer_or("seq_window_ahead", 3, 1, 100));
  if (link.has("plausibility")) {
    // Optional, each key defaulting to the NPS AUV's limits (plausibility.hpp); present but wrong is an error.
    const ConfigSection pl = link.section("plausibility");
    PlausibilityLimits& l = c.plausibility;
    constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;
    l.max_water_speed_mps = pl.number_or("max_water_speed_mps", l.max_water_speed_mps, 0.1, 100);
    l.max_current_mps = pl.number_or("max_current_mps", l.max_current_mps, 0, 100);
    l.max_position_jump_m = pl.number_or("max_position_jump_m", l.max_position_jump_m, 0, 1e6);
    l.jump_refill_s = pl.number_or("jump_refill_s", l.jump_refill_s, 0, 1e6);
    l.max_turn_rate_radps =
        kRadPerDeg * pl.number_or("max_turn_rate_deg_per_s", l.max_turn_rate_radps / kRadPerDeg, 0.1, 360);
    l.max_rudder_rate_radps =
        kRadPerDeg * pl.number_or("max_rudder_rate_deg_per_s", l.max_rudder_rate_radps / kRadPerDeg, 0.1, 1000);
  }
  if (c.transport == TransportKind::kUdp) {
    const ConfigSection udp = link.section("udp");
    c.udp_bridge = read_endpoint(udp.section("bridge"));
    c.udp_vehicle = read_endpoint(udp.section("vehicle"));
  } else {
    const ConfigSection serial = link.section("serial");
    const std::int64_t baud = serial.integer("baud", 1, 4000000);
    if (!supported_baud(baud))
      serial.fail("baud", "unsupported rate " + std::to_string(baud) +
                              " (one of 9600 19200 38400 57600 115200 230400 460800 921600)");
    c.baud = static_cast<int>(baud);
    c.bridge_device = serial.text("bridge_device");
    c.vehicle_device = serial.text("vehicle_device");
    if (c.bridge_device.empty()) serial.fail("bridge_device", "expected a tty path");
    if (c.vehicle_device.empty()) serial.fail("vehicle_device", "expected a tty path");
  }
  if (link.has("auth")) {
    const ConfigSection auth = link.section("auth");
    c.key_file = auth.path("key_file");  // relative to the link file
    if (c.max_line_length < longest_valid_sentence(true))
      link.fail("max_line_length", "a tagged sentence takes up to " + std::to_string(longest_valid_sentence(true)) +
                                       " bytes; raise it to at least that");
  }
  file.check_no_unknown_keys();
  return c;
}

LinkKey load_link_key(const std::string& path) {
  const std::string at = "link key file " + path;
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) throw KeyFileError(at + ": " + std::strerror(errno) + " (make one with scripts/make_link_key.sh)");
  struct stat st {};
  std::string text;
  std::string problem;
  if (fstat(fd, &st) != 0) {
    problem = std::string("cannot be examined: ") + std::strerror(errno);
  } else if (!S_ISREG(st.st_mode)) {
    problem = "is not a regular file";
  } else if ((st.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    problem = std::string("has mode ") + mode + ": group or others can read or change it; chmod 600 " + path;
  } else if (st.st_size > 8192) {
    problem = "is longer than 8192 bytes: not a key file";
  } else {
    char buf[8193];
    ssize_t n = 0;
    while ((n = read(fd, buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(n));
    if (n < 0) problem = std::string("cannot be read: ") + std::strerror(errno);
    volatile char* wipe = buf;
    for (std::size_t i = 0; i < sizeof buf; ++i) wipe[i] = 0;
  }
  close(fd);
  if (!problem.empty()) throw KeyFileError(at + " " + problem);
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  const std::size_t last = text.find_last_not_of(" \t\r\n");
  const std::string_view hex =
      first == std::string::npos ? std::string_view() : std::string_view(text).substr(first, last - first + 1);
  try {
    LinkKey key = LinkKey::from_hex(hex);
    for (char& ch : text) ch = 0;
    return key;
  } catch (const std::invalid_argument& e) {
    for (char& ch : text) ch = 0;
    throw KeyFileError(at + " is not a key: " + e.what() +
                       " (expected hex digits, as scripts/make_link_key.sh writes)");
  }
}

LinkConfig load_link_or_exit(const CommandLine& cli, LinkSide side, const std::string& program) {
  LinkConfig link;
  try {
    link = load_link_config(resolve_link_path(cli.value_or("link", "udp")));
  } catch (const ConfigError& e) {
    std::cerr << program << ": configuration error: " << e.what() << "\n";
    std::exit(kExitConfigError);
  }
  if (auto d = cli.value("device")) {
    if (link.transport != TransportKind::kSerial) cli.usage_error("--device needs a serial link file");
    (side == LinkSide::kBridge ? link.bridge_device : link.vehicle_device) = *d;
  }
  return link;
}

std::string missing_key_problem(const LinkConfig& link) {
  if (link.transport != TransportKind::kUdp || !link.key_file.empty()) return "";
  for (const UdpEndpoint* end : {&link.udp_bridge, &link.udp_vehicle})
    if (end->host.rfind("127.", 0) != 0)
      return "the UDP link reaches " + end->host +
             ", off this host's loopback, with no key: anyone on that "
             "network could send the vehicle demands or the bridge states; give link.auth.key_file in " +
             link.file + " or --key FILE (scripts/make_link_key.sh makes one)";
  return "";
}

std::optional<LinkKey> load_key_or_exit(const CommandLine& cli, LinkConfig& link, const std::string& program) {
  if (auto k = cli.value("key")) link.key_file = *k;
  if (const std::string problem = missing_key_problem(link); !problem.empty()) {
    std::cerr << program << ": configuration error: " << problem << "\n";
    std::exit(kExitConfigError);
  }
  if (link.key_file.empty()) return std::nullopt;
  try {
    return load_link_key(link.key_file);
  } catch (const KeyFileError& e) {
    std::cerr << program << ": configuration error: " << e.what() << "\n";
    std::exit(kExitConfigError);
  }
}

std::string LinkConfig::describe(LinkSide side) const {
  if (transport == TransportKind::kUdp) {
    const UdpEndpoint& local = side == LinkSide::kBridge ? udp_bridge : udp_vehicle;
    const UdpEndpoint& peer = side == LinkSide::kBridge ? udp_vehicle : udp_bridge;
    return "udp " + local.host + ":" + std::to_string(local.port) + " <-> " + peer.host + ":" +
           std::to_string(peer.port);
  }
  return "serial " + (side == LinkSide::kBridge ? bridge_device : vehicle_device) + " at " + std::to_string(baud) +
         " baud";
}

std::string example_link_yaml() {
  std::string serial = serial_yaml::kExampleMissionYaml, commented;
  std::size_t start = 0;
  while (start < serial.size()) {
    const std::size_t nl = serial.find('\n', start);
    const std::string line = serial.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
    commented += line.empty() ? "#\n" : "# " + line + "\n";
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  return std::string(udp_yaml::kExampleMissionYaml) + "\n# ---- or a serial link, config/bridge/serial.yaml: ----\n" +
         commented;
}

}  // namespace auv::link

// A test's impostor under DDS-Security (tests/integration/test_security.py): a participant that
// authenticates with whatever identity <dir>/<name>_cert.pem holds (a valid certificate of the
// project's CA, but another program's) and announces in its USER_DATA, as its participant name and
// as the source of its events, the program it is not. It writes an abort event of that vehicle every
// 20 ms until killed or SECONDS have passed, and says on stdout how many readers its writer matches
// ("auv/event matched by N readers").
// Usage: auv_test_impostor DOMAIN SECURITY_DIR NAME VEHICLE SECONDS
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "auv/common/dds.hpp"
#include "auv/common/node.hpp"
#include "auv/common/vehicle_side.hpp"

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: auv_test_impostor DOMAIN SECURITY_DIR NAME VEHICLE SECONDS\n");
    return 2;
  }
  const std::string name = argv[3];
  const auto vehicle = static_cast<std::uint32_t>(std::stoul(argv[4]));
  auv::dds::DdsOptions options;
  options.domain_id = std::atoi(argv[1]);
  options.security_dir = argv[2];
  options.partition = auv::vehicle_partition(vehicle);
  options.user_data = auv::announce(name, vehicle);
  try {
    auv::dds::Participant participant(options, name);
    auv::dds::Writer<auv::msg::MissionEvent> events(participant);
    auv::msg::MissionEvent e;
    e.vehicle_id(vehicle);
    e.source(name);
    e.severity(auv::msg::EVENT_ABORT);
    e.code("impostor");
    e.text("an impostor's abort: this must not end the mission");
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(std::atoi(argv[5]));
    int matched = 0;
    for (unsigned long long seq = 0; std::chrono::steady_clock::now() < end; ++seq) {
      if (events.matched() != matched) {
        matched = events.matched();
        std::printf("auv/event matched by %d readers\n", matched);
        std::fflush(stdout);
      }
      e.seq(seq);
      events.write(e);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "auv_test_impostor: %s\n", ex.what());
    return 1;
  }
  return 0;
}

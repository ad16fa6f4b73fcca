// auv_monitor: a live web page of every vehicle on the domain, served on 127.0.0.1 by cpp-httplib:
// the page (embedded), a JSON snapshot (/api/state) and server-sent events (/events) with a new
// snapshot as the vehicles tick. A reader only: it writes nothing on DDS, and announces itself as
// auv_monitor (never a vehicle side, never counted as serving a vehicle). The samples go into the
// FleetView (fleet_readers), its snapshots out through the MonitorServer (monitor_server).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include "auv/common/mission_config.hpp"
#include "auv/common/runtime.hpp"
#include "auv/common/tool.hpp"
#include "fleet_readers.hpp"
#include "fleet_view.hpp"
#include "monitor_info.hpp"
#include "monitor_logic.hpp"
#include "monitor_server.hpp"

int main(int argc, char** argv) {
  namespace mon = auv::monitor;
  const auv::ProgramInfo info = auv::monitor_info();
  const auv::CommandLine cli(info, argc, argv, 0, 0);
  const auv::ToolSetup setup = auv::setup_tool(cli, info.name);
  const int port = static_cast<int>(cli.integer_or("port", 8765, 0, 65535));
  const std::string bind = cli.value_or("bind", "127.0.0.1");
  const long update_ms = cli.integer_or("update-ms", 250, 10, 60000);
  mon::MonitorParams params;
  params.silence_s = static_cast<double>(cli.integer_or("silence", 2, 1, 3600));
  mon::FleetView view(params);
  if (const auto mission_arg = cli.value("mission")) {
    const std::string path = auv::resolve_mission_path(cli, *mission_arg);
    try {
      const auv::MissionConfig m = auv::load_mission(path);
      view.set_overlay(setup.vehicle.value_or(m.vehicle_id), mon::mission_overlay(m));
    } catch (const std::exception& e) {
      std::cerr << "auv_monitor: " << e.what() << std::endl;
      return auv::kExitUsage;
    }
  }
  auv::install_stop_handlers();
  try {
    auv::dds::Participant participant(setup.dds, info.name);
    auv::dds::Signal signal;
    mon::FleetReaders readers(participant, signal);
    mon::MonitorServer server;
    server.publish(view.snapshot_json(auv::monotonic_s()));
    const int bound = server.bind(bind, port);
    if (bound <= 0) {
      std::cerr << "auv_monitor: cannot listen on " << bind << ":" << port << " (in use? choose another with --port)"
                << std::endl;
      return auv::kExitFailure;
    }
    server.start();
    std::printf("auv_monitor: http://%s:%d/ (%s)\n", bind.c_str(), bound,
                setup.vehicle ? ("vehicle " + std::to_string(*setup.vehicle)).c_str() : "every vehicle");
    std::fflush(stdout);

    mon::PublishCadence cadence(1e-3 * static_cast<double>(update_ms), view.version(), auv::monotonic_s());
    while (!auv::stop_requested()) {
      signal.wait_until(std::chrono::steady_clock::now() + std::chrono::milliseconds(50));
      const double now = auv::monotonic_s();
      readers.take(view, setup, now);
      if (cadence.due(view.version(), auv::monotonic_s())) {
        server.publish(view.snapshot_json(now));
        cadence.published(view.version(), auv::monotonic_s());
      }
    }
    return auv::kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "auv_monitor: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

// auv_monitor: a live web page of every vehicle on the domain, served on 127.0.0.1 by cpp-httplib:
// the page (embedded), a JSON snapshot (/api/state) and server-sent events (/events) with a new
// snapshot as the vehicles tick. A reader only: it writes nothing on DDS, and announces itself as
// auv_monitor (never a vehicle side, never counted as serving a vehicle).
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <iostream>
#include <mutex>
#include <thread>

#include "auv/common/mission_config.hpp"
#include "auv/common/runtime.hpp"
#include "auv/common/tool.hpp"
#include "fleet_view.hpp"
#include "web_assets.inc"
#include "monitor_info.hpp"

namespace {

using Clock = std::chrono::steady_clock;
namespace mon = auv::monitor;

// The latest snapshot, handed from the DDS loop to the HTTP threads.
class SnapshotHub {
 public:
  void publish(std::string json) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      json_ = std::move(json);
      ++version_;
    }
    cv_.notify_all();
  }
  std::string latest() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return json_;
  }
  // Waits for a snapshot newer than *seen (at most timeout); false on timeout or stop.
  bool wait_newer(std::uint64_t* seen, std::chrono::milliseconds timeout, std::string* json) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!cv_.wait_for(lock, timeout, [&] { return stopping_ || version_ > *seen; }) || stopping_) return false;
    *seen = version_;
    *json = json_;
    return true;
  }
  void stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    cv_.notify_all();
  }
  bool stopping() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return stopping_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::string json_ = "{\"vehicles\":[]}";
  std::uint64_t version_ = 0;
  bool stopping_ = false;
};

double seconds_now() { return 1e-9 * static_cast<double>(auv::monotonic_ns()); }

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = auv::monitor_info();
  const auv::CommandLine cli(info, argc, argv, 0, 0);
  const auv::ToolSetup setup = auv::setup_tool(cli, info.name);
  const int port = static_cast<int>(cli.integer_or("port", 8765, 0, 65535));
  const std::string bind = cli.value_or("bind", "127.0.0.1");
  const auto update = std::chrono::milliseconds(cli.integer_or("update-ms", 250, 10, 60000));
  mon::MonitorParams params;
  params.silence_s = static_cast<double>(cli.integer_or("silence", 2, 1, 3600));
  mon::FleetView view(params);
  if (const auto mission_arg = cli.value("mission")) {
    const std::string path = auv::resolve_mission_path(cli, *mission_arg);
    try {
      const auv::MissionConfig m = auv::load_mission(path);
      mon::MissionOverlay o;
      for (const auto& w : m.guidance.waypoints) o.waypoints.emplace_back(w.x_m, w.y_m);
      o.acceptance_radius_m = m.guidance.acceptance_radius_m;
      o.rudder_limit_rad = m.mpc.rudder_limit_rad;
      o.mission = m.name;
      view.set_overlay(setup.vehicle.value_or(m.vehicle_id), o);
    } catch (const std::exception& e) {
      std::cerr << "auv_monitor: " << e.what() << std::endl;
      return auv::kExitUsage;
    }
  }
  auv::install_stop_handlers();
  try {
    auv::dds::Participant participant(setup.dds, info.name);
    auv::dds::Signal signal;
    const char* prof = "recorder_reader";
    auv::dds::Reader<auv::msg::VehicleState> state_reader(participant, signal, prof);
    auv::dds::Reader<auv::msg::TargetContact> target_reader(participant, signal, prof);
    auv::dds::Reader<auv::msg::HeadingReference> ref_reader(participant, signal, prof);
    auv::dds::Reader<auv::msg::RudderCommand> rudder_reader(participant, signal, prof);
    auv::dds::Reader<auv::msg::MissionEvent> event_reader(participant, signal);

    SnapshotHub hub;
    hub.publish(view.snapshot_json(seconds_now()));
    httplib::Server server;
    for (const auto& asset : kWebAssets) {
      const std::string path = std::string(asset.path) == "/index.html" ? "/" : asset.path;
      server.Get(path, [&asset](const httplib::Request&, httplib::Response& res) {
        res.set_header("Cache-Control", "no-cache");
        res.set_content(asset.body, asset.type);
      });
    }
    server.Get("/api/state", [&hub](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-cache");
      res.set_content(hub.latest(), "application/json");
    });
    server.Get("/events", [&hub](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-cache");
      res.set_chunked_content_provider("text/event-stream", [&hub, seen = std::uint64_t{0}, first = true](
                                                                std::size_t, httplib::DataSink& sink) mutable {
        std::string json;
        if (first) {  // the current picture at once, then every new one
          first = false;
          json = hub.latest();
        } else if (!hub.wait_newer(&seen, std::chrono::milliseconds(1000), &json)) {
          if (hub.stopping()) return false;
          static const char kKeepAlive[] = ": keep-alive\n\n";
          return sink.write(kKeepAlive, sizeof kKeepAlive - 1);
        }
        const std::string message = "data: " + json + "\n\n";
        return sink.write(message.data(), message.size());
      });
    });
    int bound = port;
    if (port == 0) {
      bound = server.bind_to_any_port(bind);
    } else if (!server.bind_to_port(bind, port)) {
      bound = -1;
    }
    if (bound <= 0) {
      std::cerr << "auv_monitor: cannot listen on " << bind << ":" << port << " (in use? choose another with --port)"
                << std::endl;
      return auv::kExitFailure;
    }
    std::thread http([&server] { server.listen_after_bind(); });
    // However the loop below ends (stopped, or an exception from DDS), the HTTP thread is stopped
    // and joined before the server goes: a joinable std::thread destroyed would end in terminate.
    struct StopHttp {
      std::function<void()> stop;
      ~StopHttp() { stop(); }
    } stop_http{[&] {
      hub.stop();
      server.stop();
      http.join();
    }};
    std::printf("auv_monitor: http://%s:%d/ (%s)\n", bind.c_str(), bound,
                setup.vehicle ? ("vehicle " + std::to_string(*setup.vehicle)).c_str() : "every vehicle");
    std::fflush(stdout);

    auto last_publish = Clock::now();
    std::uint64_t published_version = view.version();
    while (!auv::stop_requested()) {
      signal.wait_until(Clock::now() + std::chrono::milliseconds(50));
      const double now = seconds_now();
      while (auto m = state_reader.take())
        if (setup.wants(m->vehicle_id())) view.on_state(*m, now);
      while (auto m = target_reader.take())
        if (setup.wants(m->vehicle_id())) view.on_target(*m, now);
      while (auto m = ref_reader.take())
        if (setup.wants(m->vehicle_id())) view.on_ref(*m, now);
      while (auto m = rudder_reader.take())
        if (setup.wants(m->vehicle_id())) view.on_rudder(*m, now);
      while (auto m = event_reader.take())
        if (setup.wants(m->vehicle_id())) view.on_event(*m, now);
      const auto since = Clock::now() - last_publish;
      if ((view.version() != published_version && since >= update) || since >= std::chrono::seconds(1)) {
        hub.publish(view.snapshot_json(now));
        published_version = view.version();
        last_publish = Clock::now();
      }
    }
    return auv::kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "auv_monitor: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

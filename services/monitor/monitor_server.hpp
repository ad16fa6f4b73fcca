// auv_monitor's HTTP side (cpp-httplib, its own thread): the page (embedded), the latest snapshot
// (/api/state) and server-sent events (/events), a new snapshot as the DDS loop publishes one.
// SnapshotHub hands the snapshots from the DDS loop to the HTTP threads.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace httplib {
class Server;
}

namespace auv::monitor {

class SnapshotHub {
 public:
  void publish(std::string json);
  std::string latest() const;
  // Waits for a snapshot newer than *seen (at most timeout); false on timeout or stop.
  bool wait_newer(std::uint64_t* seen, std::chrono::milliseconds timeout, std::string* json);
  void stop();
  bool stopping() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::string json_ = "{\"vehicles\":[]}";
  std::uint64_t version_ = 0;
  bool stopping_ = false;
};

class MonitorServer {
 public:
  MonitorServer();  // the routes
  // However the node ends (stopped, or an exception from DDS), the HTTP thread is stopped and
  // joined before the server goes: a joinable std::thread destroyed would end in terminate.
  ~MonitorServer();
  MonitorServer(const MonitorServer&) = delete;
  MonitorServer& operator=(const MonitorServer&) = delete;

  // The port bound on host (port 0: any free one); -1 when it cannot be.
  int bind(const std::string& host, int port);
  // Serves, in its own thread, once bound.
  void start();
  void publish(std::string json) { hub_.publish(std::move(json)); }

 private:
  SnapshotHub hub_;
  std::unique_ptr<httplib::Server> server_;
  std::thread http_;
};

}  // namespace auv::monitor

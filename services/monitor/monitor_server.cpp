#include "monitor_server.hpp"

#include <httplib.h>

#include "web_assets.inc"

namespace auv::monitor {

void SnapshotHub::publish(std::string json) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    json_ = std::move(json);
    ++version_;
  }
  cv_.notify_all();
}

std::string SnapshotHub::latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return json_;
}

bool SnapshotHub::wait_newer(std::uint64_t* seen, std::chrono::milliseconds timeout, std::string* json) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!cv_.wait_for(lock, timeout, [&] { return stopping_ || version_ > *seen; }) || stopping_) return false;
  *seen = version_;
  *json = json_;
  return true;
}

void SnapshotHub::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
}

bool SnapshotHub::stopping() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stopping_;
}

MonitorServer::MonitorServer() : server_(std::make_unique<httplib::Server>()) {
  httplib::Server& server = *server_;
  SnapshotHub& hub = hub_;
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
}

MonitorServer::~MonitorServer() {
  if (!http_.joinable()) return;
  hub_.stop();
  server_->stop();
  http_.join();
}

int MonitorServer::bind(const std::string& host, int port) {
  if (port == 0) return server_->bind_to_any_port(host);
  return server_->bind_to_port(host, port) ? port : -1;
}

void MonitorServer::start() {
  http_ = std::thread([this] { server_->listen_after_bind(); });
}

}  // namespace auv::monitor

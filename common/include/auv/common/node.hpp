// What every DDS node does before its loop: read the command line, load and check the mission
// (exit 2 on a bad file, before any DDS entity exists), and choose the domain and QoS file.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "auv/common/cli.hpp"
#include "auv/common/dds.hpp"
#include "auv/common/mission_config.hpp"
#include "auv/common/runtime.hpp"

namespace auv {

struct NodeSetup {
  MissionConfig mission;
  dds::DdsOptions dds;
  bool with_recorder = true;  // count the recorder among the readers each writer waits for
  std::chrono::milliseconds startup_timeout{30000};
  // The processes the launcher started before this one (AUV_EXPECTED_PEERS, program -> pid on
  // this host): only they count for their programs, and the vehicle side refuses to fly when
  // another participant claims one of them.
  std::map<std::string, long> expected_peers;
};

// Whether a participant profile of the shipped QoS file carries DDS off this host (the network and
// the discovery server profiles). A node refuses one without DDS-Security unless told --insecure
// (or AUV_INSECURE=1), and then warns on stderr and on auv/event (code insecure).
bool leaves_host(const std::string& participant_profile);
std::string insecure_text(const std::string& participant_profile);
void require_security_off_host(const CommandLine& cli, const std::string& program, dds::DdsOptions& dds);

// The DDS partition of one vehicle's processes: "vehicle_<id>".
std::string vehicle_partition(std::uint32_t vehicle_id);

// The options every node takes on top of its own: --domain, --qos, --without-recorder, --startup-timeout.
std::vector<CliOption> node_cli_options();

// Exits with a message on a bad command line or configuration.
NodeSetup setup_node(const CommandLine& cli, const std::string& program);
// The same for a mission the program found itself (auv_replay: the one a results folder recorded).
NodeSetup setup_node(const CommandLine& cli, const std::string& program, MissionConfig mission);

// The start gate of a writer: waits until n readers are matched on its side (only then does a
// reliable write reach them all), the start-up timeout expires, or a stop is requested.
// named: processes whose readers must be among them, by name: a count alone is also met by
// another reader of the topic (the plant reads auv/heading_ref too: a restarted guidance answered
// before the recorder had matched it, and 42 rows lacked their reference).
template <typename Msg>
bool wait_for_readers(dds::Writer<Msg>& writer, int n, std::chrono::milliseconds timeout,
                      const std::vector<std::string>& named = {}) {
  const auto all_named = [&] {
    const auto have = writer.matched_participants();
    for (const std::string& name : named)
      if (std::find(have.begin(), have.end(), name) == have.end()) return false;
    return true;
  };
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!stop_requested() && std::chrono::steady_clock::now() < until) {
    if (writer.wait_for_readers(n, std::chrono::milliseconds(100)) && all_named()) return true;
    if (writer.matched() >= n) writer.wait_for_readers(writer.matched() + 1, std::chrono::milliseconds(20));
  }
  return writer.matched() >= n && all_named();
}

// Runs an event-driven node's step (take what arrived, answer what can be answered) in the DDS
// listener thread as data arrives, which saves the main thread's wake-up on the loop's path, or in
// the main loop when the listener finds the step busy (it never blocks the listener) and on the
// main loop's period (watchdogs). One step at a time.
// Lifetime: the readers are given at construction, so they exist before the stepper and are
// destroyed after it; the destructor detaches from every reader, waiting for a call in progress,
// before the step (and whatever it captured) is destroyed. Declare the stepper after everything its
// step touches, and no DDS callback can reach a destroyed object.
class ListenerStepper {
 public:
  ListenerStepper(std::vector<dds::ReaderBase*> readers, std::function<void()> step)
      : readers_(std::move(readers)), step_(std::move(step)) {
    for (dds::ReaderBase* r : readers_)
      r->attach([this] {
        std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
        if (!lock) return false;  // the main loop is stepping: the Signal wakes it to step again
        step_();
        return true;
      });
  }
  ~ListenerStepper() {
    for (dds::ReaderBase* r : readers_) r->detach();
  }
  ListenerStepper(const ListenerStepper&) = delete;
  ListenerStepper& operator=(const ListenerStepper&) = delete;

  // Steps whenever signalled (a sample, a stop request), when next_event_s() is due (monotonic
  // seconds: the step's own timers, +inf when none) and at least every cap, until a stop is
  // requested. A node that says when its timers are due wakes only for them, not to poll: each
  // wake-up of a realtime vehicle's processes costs tens of us of CPU (docs/benchmarks.md).
  void run_until_stopped(dds::Signal& signal, const std::function<double()>& next_event_s,
                         std::chrono::milliseconds cap) {
    while (!stop_requested()) {
      double next_s;
      {
        std::lock_guard<std::mutex> lock(mutex_);  // the listeners step the same logic
        next_s = next_event_s();
      }
      // A listener's step meanwhile may set a timer this wait does not see: it is seen at the cap.
      signal.wait_until(wake_at(next_s, cap));
      std::lock_guard<std::mutex> lock(mutex_);
      step_();
    }
  }

 private:
  std::vector<dds::ReaderBase*> readers_;
  std::function<void()> step_;
  std::mutex mutex_;
};

// Lockstep runs far faster than real time and the recorder is not in the loop. Every window ticks
// the vehicle-side process (plant or bridge) waits until every reader has acknowledged the states
// written so far, so none falls further behind than the writers' history (1000, config/qos) can
// repair. Realtime never waits on a reader: logging must not hold up control.
class LockstepAckWindow {
 public:
  static constexpr std::uint64_t kWindow = 500;
  explicit LockstepAckWindow(bool lockstep) : lockstep_(lockstep) {}
  // Call before publishing the first state of tick seq (repeats of the same tick do not wait).
  template <typename Msg>
  void before_tick(dds::Writer<Msg>& state_writer, std::uint64_t seq) {
    if (!lockstep_ || seq % kWindow != 0 || (waited_ && seq == last_)) return;
    while (!stop_requested() && !state_writer.wait_for_acknowledgments(std::chrono::milliseconds(100))) {
    }
    waited_ = true;
    last_ = seq;
  }

 private:
  bool lockstep_;
  bool waited_ = false;
  std::uint64_t last_ = 0;
};

// "auv_guidance, auv_recorder (missing: auv_mpc)": the participants matched with an endpoint against
// those the loop expects, for the start-up and stall reports of the vehicle side.
std::string matched_text(std::vector<std::string> have, const std::vector<std::string>& expected);

// Logs one line on stderr, prefixed with the program name and the mission time, rate-limited by key
// (at most one line per key every interval), so a flood of bad samples cannot flood the log.
class RateLimitedLog {
 public:
  explicit RateLimitedLog(std::string program, std::chrono::milliseconds interval = std::chrono::milliseconds(2000))
      : program_(std::move(program)), interval_(interval) {}
  // Returns how many warnings of this key there have been when the line was printed, 0 when it
  // was held back.
  unsigned long warn(const std::string& key, const std::string& text);

 private:
  std::string program_;
  std::chrono::milliseconds interval_;
  std::map<std::string, std::pair<std::chrono::steady_clock::time_point, unsigned long>> last_;
};

// For what a flood can cause thousands of times a second (a link's dropped sentences): at most one
// line per key every 2 s, like RateLimitedLog, and the text is made only when the line is printed.
class ThrottledLog {
 public:
  explicit ThrottledLog(std::string program) : program_(std::move(program)) {}
  template <typename MakeText>
  void warn(const std::string& key, std::uint64_t so_far, MakeText make_text) {
    const auto now = std::chrono::steady_clock::now();
    auto it = last_.find(key);
    if (it != last_.end() && now - it->second < std::chrono::seconds(2)) return;
    last_[key] = now;
    std::cerr << (program_ + ": " + make_text() + " (" + std::to_string(so_far) + " so far)\n") << std::flush;
  }

 private:
  std::string program_;
  std::map<std::string, std::chrono::steady_clock::time_point> last_;
};

}  // namespace auv

// Process runtime helpers for the nodes: stop requests (SIGINT/SIGTERM), the monotonic clock,
// and the periodic loop with absolute deadlines.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace auv {

// Installs SIGINT/SIGTERM handlers that set a flag (stop_requested()) and wake every registered
// stop wake (on_stop_wake), so a loop sleeps until its next event instead of polling for a stop.
void install_stop_handlers();
bool stop_requested();
// Asks the process's own loops to stop, as a SIGTERM would (a node that must end itself).
void request_stop();
// Calls wake when a stop is requested (from a thread of the runtime's, never from the signal
// handler itself). Returns an id for forget_stop_wake, after which wake is not called and no call
// of it is in progress.
int on_stop_wake(std::function<void()> wake);
void forget_stop_wake(int id);

// CLOCK_MONOTONIC in ns: one system-wide clock, comparable between processes of this host.
std::int64_t monotonic_ns();
// The same in seconds: the time the *_logic state machines take as an argument.
inline double monotonic_s() { return 1e-9 * static_cast<double>(monotonic_ns()); }

// When to wake for the logic's next event (monotonic seconds): then, at the latest after cap.
inline std::chrono::steady_clock::time_point wake_at(double event_s, std::chrono::milliseconds cap) {
  const auto now = std::chrono::steady_clock::now();
  const double in_s = event_s - monotonic_s();
  if (!(in_s < 1e-3 * static_cast<double>(cap.count()))) return now + cap;  // also +inf, NaN
  return now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                   std::chrono::duration<double>(std::max(0.0, in_s)));
}

// Wakes at start + k * period on CLOCK_MONOTONIC with absolute deadlines, so lateness of one tick
// never accumulates into the next. Keeps its own timing counters.
class PeriodicClock {
 public:
  PeriodicClock(std::int64_t start_ns, std::int64_t period_ns);
  // Sleeps until tick k is due (returns at once when it is already due). Returns the lateness [ns].
  std::int64_t sleep_until_tick(std::uint64_t k);
  std::int64_t tick_time_ns(std::uint64_t k) const { return start_ns_ + static_cast<std::int64_t>(k) * period_ns_; }
  std::int64_t period_ns() const { return period_ns_; }
  std::uint64_t overruns() const { return overruns_; }  // ticks woken more than a period late
  std::int64_t max_lateness_ns() const { return max_lateness_ns_; }

 private:
  std::int64_t start_ns_, period_ns_;
  std::uint64_t overruns_ = 0;
  std::int64_t max_lateness_ns_ = 0;
};

// A failed write to the results (disk full, I/O error): names the file and the system's reason.
class StorageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes a file atomically (temporary file + rename), so a reader or a killed run never sees half of
// it: on any error the temporary file is removed, the old file stays as it was, and StorageError
// says why.
void write_file_atomically(const std::string& path, const std::string& content);

// Makes dir (with its parents) the results folder of a new run: "" when it is ready, else why not
// (exit 2): it cannot be created, is not writable, or holds an earlier run's results (metrics.json)
// and replace is false. With replace the earlier run's files (results and plots) are removed first,
// so nothing of it can pass for this run's.
std::string prepare_results_folder(const std::string& dir, bool replace);

// Space taken on the results disk at the start and given back when it is needed: for the last
// metrics.json of a run whose disk filled up (written atomically, so it needs room for a new copy).
// A hidden file of `bytes` zeros; release() (or the destructor) removes it.
class SpaceReserve {
 public:
  SpaceReserve(std::string path, std::size_t bytes);  // throws StorageError
  ~SpaceReserve() { release(); }
  SpaceReserve(const SpaceReserve&) = delete;
  SpaceReserve& operator=(const SpaceReserve&) = delete;
  void release();

 private:
  std::string path_;
  bool held_ = false;
};

// A file written in whole records (CSV rows): each append reaches the kernel at once (a killed
// run keeps every row written), and one that cannot be written whole (disk full) is cut back, so
// the file always ends with the last whole record; StorageError then names the file and the reason.
class RecordFile {
 public:
  explicit RecordFile(std::string path);  // creates or truncates; throws StorageError
  ~RecordFile();
  RecordFile(const RecordFile&) = delete;
  RecordFile& operator=(const RecordFile&) = delete;
  void append(const std::string& record);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
  long long size_ = 0;  // bytes of whole records
};

}  // namespace auv

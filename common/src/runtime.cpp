#include "auv/common/runtime.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

namespace auv {
namespace {
volatile std::sig_atomic_t g_stop = 0;
int g_stop_pipe[2] = {-1, -1};  // the handler writes a byte, the waker thread reads it

// The registered wakes. Never destroyed: the waker thread may still run at static destruction.
struct StopWakes {
  std::mutex mutex;
  std::map<int, std::function<void()>> wakes;
  int next_id = 0;
};
StopWakes& stop_wakes() {
  static StopWakes* wakes = new StopWakes;
  return *wakes;
}

void wake_all() {
  StopWakes& w = stop_wakes();
  std::lock_guard<std::mutex> lock(w.mutex);
  for (auto& [id, wake] : w.wakes) wake();
}

void on_stop_signal(int) {
  g_stop = 1;
  const int saved = errno;
  if (g_stop_pipe[1] >= 0) {
    const ssize_t ignored = ::write(g_stop_pipe[1], "s", 1);  // async-signal-safe; full pipe: a wake is pending
    (void)ignored;
  }
  errno = saved;
}
}  // namespace

int on_stop_wake(std::function<void()> wake) {
  StopWakes& w = stop_wakes();
  std::lock_guard<std::mutex> lock(w.mutex);
  w.wakes[w.next_id] = std::move(wake);
  return w.next_id++;
}

void forget_stop_wake(int id) {
  StopWakes& w = stop_wakes();
  std::lock_guard<std::mutex> lock(w.mutex);
  w.wakes.erase(id);
}

void install_stop_handlers() {
  if (g_stop_pipe[0] < 0 && ::pipe2(g_stop_pipe, O_CLOEXEC) == 0) {
    ::fcntl(g_stop_pipe[1], F_SETFL, O_NONBLOCK);
    std::thread([] {
      char byte;
      for (;;) {
        const ssize_t n = ::read(g_stop_pipe[0], &byte, 1);
        if (n == 1) wake_all();
        else if (n < 0 && errno == EINTR) continue;
        else return;
      }
    }).detach();
  }
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  // Started by a launcher that exports AUV_PARENT_PID: stop when it dies, even by SIGKILL, so a
  // mission never leaves orphan processes behind.
  if (const char* parent = std::getenv("AUV_PARENT_PID")) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (std::atol(parent) != static_cast<long>(getppid())) g_stop = 1;  // it died before prctl
  }
}

bool stop_requested() { return g_stop != 0; }
void request_stop() {
  g_stop = 1;
  wake_all();
}

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

PeriodicClock::PeriodicClock(std::int64_t start_ns, std::int64_t period_ns)
    : start_ns_(start_ns), period_ns_(period_ns) {}

std::int64_t PeriodicClock::sleep_until_tick(std::uint64_t k) {
  const std::int64_t due = tick_time_ns(k);
  timespec ts{};
  ts.tv_sec = due / 1000000000LL;
  ts.tv_nsec = due % 1000000000LL;
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    if (stop_requested()) break;
  }
  const std::int64_t late = monotonic_ns() - due;
  if (late > max_lateness_ns_) max_lateness_ns_ = late;
  if (late > period_ns_) ++overruns_;
  return late;
}

namespace {
std::string system_error_text(const std::string& what, const std::string& path) {
  return "cannot " + what + " " + path + ": " + std::strerror(errno);
}

// Writes all of data to fd; false (errno set) when it could not.
bool write_all(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    if (w == 0) {
      errno = EIO;
      return false;
    }
    data += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}
}  // namespace

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw StorageError(system_error_text("create", tmp));
  if (!write_all(fd, content.data(), content.size())) {
    const std::string why = system_error_text("write", tmp);
    ::close(fd);
    ::unlink(tmp.c_str());
    throw StorageError(why);
  }
  if (::close(fd) != 0) {
    const std::string why = system_error_text("write", tmp);
    ::unlink(tmp.c_str());
    throw StorageError(why);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = system_error_text("rename " + tmp + " to", path);
    ::unlink(tmp.c_str());
    throw StorageError(why);
  }
}

std::string prepare_results_folder(const std::string& dir, bool replace) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return "cannot create the results folder " + dir + ": " + ec.message();
  if (!fs::is_directory(dir, ec)) return "the results folder " + dir + " is not a folder";
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    return "cannot write into the results folder " + dir + ": " + std::strerror(errno);
  if (fs::exists(dir + "/metrics.json", ec) && !replace)
    return dir +
           " holds the results of an earlier run (metrics.json): give another folder, or --replace to "
           "remove them first";
  if (!replace) return "";
  for (const char* name : {"metrics.json", "metrics.json.tmp", "log.csv", "timing.csv", "events.csv", "mission.mcap",
                           "mission.yaml", ".metrics.reserve"})
    fs::remove(dir + "/" + name, ec);
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().extension() == ".png") fs::remove(entry.path(), ec);
  if (fs::exists(dir + "/metrics.json", ec)) return "cannot remove the earlier run's " + dir + "/metrics.json";
  return "";
}

SpaceReserve::SpaceReserve(std::string path, std::size_t bytes) : path_(std::move(path)) {
  const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw StorageError(system_error_text("create", path_));
  held_ = true;
  const std::string zeros(bytes, '\0');  // written, not sparse: the blocks are really taken
  const bool written = write_all(fd, zeros.data(), zeros.size());
  const std::string why = written ? "" : system_error_text("write", path_);
  ::close(fd);
  if (!written) {
    release();
    throw StorageError(why);
  }
}

void SpaceReserve::release() {
  if (held_) ::unlink(path_.c_str());
  held_ = false;
}

RecordFile::RecordFile(std::string path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw StorageError(system_error_text("create", path_));
}

RecordFile::~RecordFile() {
  if (fd_ >= 0) ::close(fd_);
}

void RecordFile::append(const std::string& record) {
  if (write_all(fd_, record.data(), record.size())) {
    size_ += static_cast<long long>(record.size());
    return;
  }
  const std::string why = system_error_text("write", path_);
  // Cut the torn record off, so the file ends with the last whole one.
  if (::ftruncate(fd_, size_) != 0 || ::lseek(fd_, size_, SEEK_SET) < 0)
    throw StorageError(why + "; cutting it back to its last whole record failed too: " + std::strerror(errno));
  throw StorageError(why);
}

}  // namespace auv

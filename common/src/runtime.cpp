#include "auv/common/runtime.hpp"

#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <ctime>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace auv {
namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_stop_signal(int) { g_stop = 1; }
}  // namespace

void install_stop_handlers() {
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

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << content;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

}  // namespace auv

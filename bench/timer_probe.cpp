// auv_bench_timer_probe: the floor of the realtime clock. The plant's own pacing (auv::PeriodicClock:
// absolute deadlines on CLOCK_MONOTONIC) with nothing else: no DDS, no computation. It wakes every
// --period-ms for --ticks ticks, starting --offset-ms from now, and writes when each tick woke, so
// its tick-period jitter is what this machine's scheduler allows, measured beside the plant's.
#include <cstdint>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "auv/common/cli.hpp"
#include "auv/common/runtime.hpp"

int main(int argc, char** argv) {
  auv::ProgramInfo info;
  info.name = "auv_bench_timer_probe";
  info.summary = "the realtime clock's floor: the plant's periodic clock with nothing else to do";
  info.usage = "auv_bench_timer_probe --out FILE [--period-ms P] [--ticks N] [--offset-ms O]";
  info.description =
      "Writes FILE: seq,due_mono_ns,woke_mono_ns per tick (CLOCK_MONOTONIC). Exit codes: 0 done,\n"
      "1 cannot write FILE, 2 bad command line.";
  info.interface = "no DDS; writes FILE\n";
  info.options = {{"out", "FILE", "where to write the wake-up times"},
                  {"period-ms", "P", "tick period [ms] (default 500)"},
                  {"ticks", "N", "ticks (default 121)"},
                  {"offset-ms", "O", "first tick this long after start (default 0)"}};
  const auv::CommandLine cli(info, argc, argv, 0, 0);
  const auto out = cli.value("out");
  if (!out) cli.usage_error("--out FILE is required");
  const std::int64_t period = 1000000LL * cli.integer_or("period-ms", 500, 1, 60000);
  const long ticks = cli.integer_or("ticks", 121, 1, 1000000);
  const std::int64_t offset = 1000000LL * cli.integer_or("offset-ms", 0, 0, 60000);
  auv::install_stop_handlers();
  auv::PeriodicClock clock(auv::monotonic_ns() + offset, period);
  std::vector<std::int64_t> woke;
  woke.reserve(static_cast<std::size_t>(ticks));
  for (long k = 0; k < ticks && !auv::stop_requested(); ++k) {
    clock.sleep_until_tick(static_cast<std::uint64_t>(k));
    woke.push_back(auv::monotonic_ns());
  }
  std::string csv = "seq,due_mono_ns,woke_mono_ns\n";
  for (std::size_t k = 0; k < woke.size(); ++k)
    csv += std::to_string(k) + "," + std::to_string(clock.tick_time_ns(k)) + "," + std::to_string(woke[k]) + "\n";
  try {
    auv::write_file_atomically(*out, csv);
  } catch (const std::exception& e) {
    std::cerr << "auv_bench_timer_probe: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
  return auv::kExitOk;
}

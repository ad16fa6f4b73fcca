// auv_recorder: subscribes to every topic and writes the mission log. A row is written when the four
// samples of a tick are in, in seq order, and flushed at once; metrics.json is rewritten every
// second and at the end. Exits 0 after the tick marked mission_complete.
#include <sys/stat.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>

#include "auv/common/angles.hpp"
#include "auv/common/node.hpp"
#include "auv/common/runtime.hpp"
#include "mission_log.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

auv::ProgramInfo program_info() {
  auv::ProgramInfo p;
  p.name = "auv_recorder";
  p.summary = "the mission log: every topic to CSV, plus the metrics summary";
  p.usage = "auv_recorder MISSION --out DIR [--progress] [options]";
  p.description =
      "MISSION is a name in config/missions/ or a path to a mission file. Writes DIR/log.csv (one\n"
      "row per tick, every field, SI units), DIR/timing.csv (wall-clock receive and solve times),\n"
      "DIR/metrics.json (rewritten every second and at the end, atomically) and DIR/mission.yaml\n"
      "(the mission flown). Rows are flushed as they are written: a killed run keeps every tick it\n"
      "had. A row is written once its tick is final: the next tick's state is in, or it is the last;\n"
      "a tick still missing samples (or holding a failsafe command) 1 s after the next state is\n"
      "written as it is, the samples that never came NaN and flagged in the column missing\n"
      "(1 contact, 2 reference, 4 rudder).\n"
      "A tick still incomplete when 50 later ticks (or the last one) are complete is skipped and counted\n"
      "(ticks_skipped; incomplete_ticks counts those and the rows with missing samples). Exits 0\n"
      "after the tick marked mission_complete; on SIGINT/SIGTERM it\n"
      "writes metrics with completed = false and exits 3. Exit codes: 1 failure, 2 bad configuration.\n"
      "The progress line (--progress) goes to stderr, everything else to stdout.";
  p.interface =
      "auv_recorder\n"
      "  reads  auv/state        auv::msg::VehicleState     profile recorder_reader\n"
      "  reads  auv/target       auv::msg::TargetContact    profile recorder_reader\n"
      "  reads  auv/heading_ref  auv::msg::HeadingReference profile recorder_reader\n"
      "  reads  auv/rudder       auv::msg::RudderCommand    profile recorder_reader\n"
      "  writes DIR/log.csv, DIR/timing.csv, DIR/metrics.json, DIR/mission.yaml\n";
  p.example = std::string("# auv_recorder reads the whole mission file (for the metrics):\n") +
              auv::example_mission_yaml();
  p.options = auv::dds_cli_options();
  p.options.insert(p.options.begin(), {{"out", "DIR", "results folder (created if missing)"},
                                       {"progress", "", "show a progress line on stderr"}});
  return p;
}

constexpr int kExitStopped = 3;
constexpr std::uint64_t kSkipAfter = 50;  // later complete ticks before an incomplete one is skipped
// How long after the next tick's state a provisional tick is written as it is. Samples of different
// writers are not ordered: the MPC's rudder(k) may reach us after the plant's state(k+1). They are
// milliseconds apart; a process that is down is much longer away.
constexpr auto kGrace = std::chrono::seconds(1);
// Between notifications, drain anyway this often: the first sample of a run sometimes comes with no
// listener notification (seen as tick 0 taken at the next periodic drain), and this bounds that.
constexpr auto kFallbackPeriod = std::chrono::milliseconds(10);

struct Pending {
  std::optional<auv::msg::VehicleState> state;
  std::optional<auv::msg::TargetContact> contact;
  std::optional<auv::msg::HeadingReference> ref;
  std::optional<auv::msg::RudderCommand> rudder;
  auv::recorder::TickTiming timing;
  Clock::time_point state_arrival{};
  bool complete() const { return state && contact && ref && rudder; }
  // Still waiting for something: a sample, or the real answer behind a failsafe command.
  bool provisional() const { return !complete() || rudder->failsafe(); }
};

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = program_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  const auv::NodeSetup setup = auv::setup_node(cli, info.name);
  const auv::MissionConfig& mission = setup.mission;
  const auto out = cli.value("out");
  if (!out) cli.usage_error("--out DIR is required");
  if (mkdir(out->c_str(), 0755) != 0 && errno != EEXIST) {
    std::cerr << "auv_recorder: cannot create " << *out << ": " << std::strerror(errno) << "\n";
    return auv::kExitFailure;
  }
  const bool progress = cli.flag("progress");
  auv::install_stop_handlers();
  try {
    {
      std::ifstream src(mission.file);
      std::ofstream dst(*out + "/mission.yaml");
      dst << src.rdbuf();
    }
    auv::recorder::MissionLog log(mission, *out);
    log.write_metrics(false, 0);
    auv::dds::DdsOptions dds = setup.dds;
    auv::dds::Participant participant(dds, "auv_recorder");
    auv::dds::Signal signal;
    const char* prof = "recorder_reader";
    auv::dds::Reader<auv::msg::VehicleState> state_reader(participant, signal, prof);
    auv::dds::Reader<auv::msg::TargetContact> target_reader(participant, signal, prof);
    auv::dds::Reader<auv::msg::HeadingReference> ref_reader(participant, signal, prof);
    auv::dds::Reader<auv::msg::RudderCommand> rudder_reader(participant, signal, prof);

    std::map<std::uint64_t, Pending> pending;
    std::optional<std::uint64_t> next;  // next seq to write
    std::uint64_t skipped = 0;  // ticks never written (no state, or abandoned)
    bool completed = false;
    auto last_metrics = Clock::now(), last_progress = Clock::now() - 1s;
    auv::recorder::TickRecord last{};
    bool have_last = false;

    while (!completed && !auv::stop_requested()) {
      signal.wait_until(Clock::now() + kFallbackPeriod);
      const std::int64_t now_ns = auv::monotonic_ns();
      auto slot = [&](std::uint64_t seq) -> Pending* {
        if (next && seq < *next) return nullptr;  // already written (a re-sent sample)
        return &pending[seq];
      };
      while (auto m = state_reader.take())
        if (auto* p = slot(m->seq())) {
          if (!p->state) {
            p->timing.state_rx_ns = now_ns;
            p->state_arrival = Clock::now();
          }
          p->state = *m;
        }
      while (auto m = target_reader.take())
        if (auto* p = slot(m->seq())) p->contact = *m;
      while (auto m = ref_reader.take())
        if (auto* p = slot(m->seq())) p->ref = *m;
      while (auto m = rudder_reader.take())
        if (auto* p = slot(m->seq())) {
          // A failsafe answer may be followed by the real one for the same tick: keep the real one.
          if (!p->rudder || p->rudder->failsafe()) { p->rudder = *m; p->timing.rudder_rx_ns = now_ns; }
        }
      if (!next && !pending.empty()) next = pending.begin()->first;  // joined late: start where data starts

      while (next && !completed) {
        auto it = pending.find(*next);
        // A tick is final once the plant has moved on (the next state is in) or it is the last:
        // until then a failsafe rudder may still be replaced by the real answer. A tick the plant
        // left without some of its samples (a process was down) is written with what is there.
        const auto following = pending.find(*next + 1);
        const bool final_tick = it != pending.end() && it->second.state && it->second.ref &&
                                it->second.ref->mission_complete() &&
                                (!it->second.provisional() || Clock::now() - it->second.state_arrival >= kGrace);
        const bool moved_on = following != pending.end() && following->second.state &&
                              (!it->second.provisional() || Clock::now() - following->second.state_arrival >= kGrace);
        if (it != pending.end() && it->second.state && (final_tick || moved_on)) {
          const Pending& p = it->second;
          auv::recorder::TickRecord t;
          t.state = *p.state;
          t.contact = p.contact ? *p.contact : auv::recorder::missing_contact(t.state);
          t.ref = p.ref ? *p.ref : auv::recorder::missing_ref(t.state);
          t.rudder = p.rudder ? *p.rudder : auv::recorder::missing_rudder(t.state);
          t.missing = (p.contact ? 0 : auv::recorder::kMissingContact) | (p.ref ? 0 : auv::recorder::kMissingRef) |
                      (p.rudder ? 0 : auv::recorder::kMissingRudder);
          it->second.timing.solve_time_us = t.rudder.solve_time_us();
          log.write(t, it->second.timing);
          last = t;
          have_last = true;
          completed = t.ref.mission_complete();
          pending.erase(it);
          ++*next;
          continue;
        }
        // Skip a tick that will not complete: enough later ticks are complete already, or the
        // mission's last tick is in (nothing will come after it).
        std::uint64_t later_complete = 0;
        bool end_is_in = false;
        for (const auto& [seq, p] : pending)
          if (seq > *next && p.complete()) {
            ++later_complete;
            end_is_in = end_is_in || p.ref->mission_complete();
          }
        if (later_complete < kSkipAfter && !end_is_in) break;
        std::cout << "auv_recorder: tick " << *next << " never completed; skipped" << std::endl;
        if (it != pending.end()) pending.erase(it);
        ++skipped;
        ++*next;
      }

      const auto now = Clock::now();
      if (progress && have_last && (now - last_progress > 200ms || completed)) {
        std::fprintf(stderr, "\r[%s] tick %llu/%llu  x %8.1f m  y %8.1f m  heading error %6.1f deg  rudder %6.1f deg ",
                     mission.name.c_str(), static_cast<unsigned long long>(last.state.seq() + 1),
                     static_cast<unsigned long long>(mission.ticks), last.state.x(), last.state.y(),
                     auv::rad2deg(auv::angle_diff(last.state.psi(), last.ref.psi_ref())),
                     auv::rad2deg(last.rudder.delta()));
        last_progress = now;
      }
      if (now - last_metrics > 1s) {
        log.write_metrics(false, skipped);
        last_metrics = now;
      }
    }
    log.write_metrics(completed, skipped);
    if (progress) std::fprintf(stderr, "\n");
    std::cout << "auv_recorder: " << log.metrics().ticks() << " ticks written to " << *out
              << (completed ? " (mission complete)" : " (stopped before the end)") << std::endl;
    return completed ? auv::kExitOk : kExitStopped;
  } catch (const std::exception& e) {
    std::cerr << "auv_recorder: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

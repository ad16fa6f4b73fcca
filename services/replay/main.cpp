// auv_replay: a recorded flight's vehicle side played back into live guidance and MPC, by auv_plant's
// tick protocol (VehicleTicks), their answers compared with the recorded ones bit for bit
// (ReplayLogic, Comparison). The recorded states are replayed open loop; see replay_info.cpp.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "auv/common/config_reader.hpp"
#include "auv/common/loop_node.hpp"
#include "auv/common/mission_config.hpp"
#include "recording_files.hpp"
#include "replay_info.hpp"
#include "replay_logic.hpp"
#include "vehicle_ticks.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;

int main(int argc, char** argv) {
  const auv::ProgramInfo info = auv::replay_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  const std::string results = cli.positional()[0], out = cli.value_or("out", results + "/replay");
  std::error_code ec;
  if (fs::exists(out, ec) && fs::equivalent(out, results, ec)) cli.usage_error("--out must not be RESULTS_DIR itself");
  std::optional<std::uint32_t> vehicle;
  if (cli.value("vehicle")) vehicle = static_cast<std::uint32_t>(cli.integer_or("vehicle", 0, 0, 0x7fffffffL));
  const auto mission_arg = cli.value("mission");
  auv::replay::ReplayInput in;
  try {
    in = auv::replay::read_replay_input(
        results, out, mission_arg ? std::optional(auv::resolve_mission_path(cli, *mission_arg)) : std::nullopt,
        vehicle);
  } catch (const auv::ConfigError& e) {
    std::cerr << "auv_replay: configuration error: " << e.what() << "\n";
    return auv::kExitConfigError;
  } catch (const auv::replay::RecordingError& e) {
    std::cerr << "auv_replay: " << e.what() << "\n";
    return auv::kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "auv_replay: " << e.what() << "\n";
    return auv::kExitFailure;
  }
  const auv::replay::Recording& rec = in.recording;
  auv::MissionConfig& mission = in.mission;
  const std::string& mission_file = in.mission_file;
  mission.clock = cli.flag("realtime") ? auv::ClockMode::kRealtime : auv::ClockMode::kLockstep;
  auv::NodeSetup setup = auv::setup_node(cli, info.name, mission);
  setup.with_recorder = false;
  auv::install_stop_handlers();
  try {
    std::vector<std::unique_ptr<auv::replay::Child>> children;
    if (!cli.flag("join"))
      children = auv::replay::start_loop(auv::replay::loop_args(cli, setup, in.loadable_file), out + "/logs");
    auv::LoopNode node(setup, info.name);
    auv::VehicleSideGuard guard(node.participant(), mission.vehicle_id);
    if (const std::string busy =
            guard.flight_in_progress(std::min<std::chrono::milliseconds>(setup.startup_timeout, 2s), 150ms);
        guard.refuse(info.name) || !busy.empty()) {
      if (!busy.empty()) std::cerr << "auv_replay: refusing to start: " << busy << "\n";
      return auv::kExitRefused;
    }
    auv::dds::Writer<auv::msg::VehicleState> state_writer(node.participant());
    auv::dds::Writer<auv::msg::TargetContact> target_writer(node.participant());
    auv::AdmittedReader<auv::msg::RudderCommand> rudder(node, {"auv_mpc"}, "a rudder command");
    auv::AdmittedReader<auv::msg::HeadingReference> refs(node, {"auv_guidance"}, "a heading reference");
    auv::AdmittedReader<auv::msg::MissionEvent> events(node, {"auv_guidance", "auv_mpc"}, "an event");
    const auv::VehicleSideLinks loop(state_writer, target_writer, rudder.reader(), false);
    auv::plant::TickRules rules = auv::plant::plant_tick_rules(mission, 1e-3 * setup.startup_timeout.count());
    rules.ticks = rec.flight.ticks.size();
    auv::plant::VehicleTicks ticks(rules, [&loop] { return loop.text(); });
    auv::replay::ReplayLogic replay(mission, rec.flight);
    auv::recorder::MissionLog log(mission, out);
    std::optional<std::string> failure;  // why the replay could not go on (a child gone, a stall)
    bool ended = false;                  // the live guidance or MPC ended the mission
    auv::plant::TickActions unanswered;
    unanswered.fly_missing = true;
    const auto act = [&](const auv::plant::TickActions& a) {
      if (a.fly || a.fly_missing) {
        auv::recorder::TickTiming timing;
        const auv::recorder::TickRecord row = replay.close_tick();
        timing.solve_time_us = row.missing & auv::recorder::kMissingRudder ? 0 : row.rudder.solve_time_us();
        log.write(row, timing);
      }
      if (a.publish) {
        state_writer.write(replay.state());
        target_writer.write(replay.contact());
      }
      for (const auv::Note& n : a.notes) {
        node.health().say(n);
        if (n.abort()) failure = n.text;
      }
    };
    std::string gate_warning;
    if (const std::string gate = loop.start_gate(state_writer, target_writer, setup.startup_timeout, &gate_warning);
        !gate.empty())
      failure = gate;
    else act(ticks.start(auv::monotonic_s()));
    if (!cli.flag("quiet"))
      std::cerr << "auv_replay: replaying " << rec.flight.ticks.size() << " ticks of " << results << " with "
                << mission_file << " (" << auv::to_string(mission.clock) << ", domain " << setup.dds.domain_id << ")\n";
    const auto close_if_answered = [&] {
      if (!replay.answered() || !ticks.awaiting_answer()) return;
      const bool handshake = ticks.phase() == auv::plant::VehicleTicks::Phase::kHandshake;
      act(ticks.answered(auv::monotonic_s()));
      if (handshake) replay.restart_tick();  // tick 0 is out afresh: its answers come anew
    };
    std::uint64_t shown = 0;  // the progress line's last tick
    while (!failure && !auv::stop_requested() && !ticks.done()) {
      node.signal().wait_until(auv::wake_at(ticks.next_event_s(), 100ms));
      for (const auto& c : children)
        if (const auto code = c->exited())
          failure = c->name() + " exited with code " + std::to_string(*code) + " (" + c->log() + "):\n" +
                    auv::replay::tail_lines(c->log(), 8);
      while (auto e = events.take()) {
        log.write_event(e->msg);
        if (e->msg.severity() != auv::msg::EVENT_ABORT || e->msg.source() == info.name) continue;
        std::cerr << "auv_replay: " << e->msg.source() << " ended the mission at tick " << e->msg.seq() << "\n";
        ended = true;  // its tick is logged without what did not come, as the recorder logs it
        if (replay.tick() < replay.recorded_ticks()) act(unanswered);
      }
      if (ended) break;
      while (auto r = refs.take()) {
        if (replay.take(r->msg) == auv::replay::Taken::kAnswer && r->msg.mission_complete())
          ticks.complete_at(r->msg.seq());
        close_if_answered();
      }
      while (auto s = rudder.take()) {
        if (replay.take(s->msg) == auv::replay::Taken::kFailsafe) ticks.failsafe_offered(s->msg.seq());
        close_if_answered();
      }
      act(ticks.on_time(auv::monotonic_s()));
      if (!cli.flag("quiet") && replay.tick() % 100 == 0 && replay.tick() > shown && (shown = replay.tick()))
        std::cerr << "\rauv_replay: tick " << replay.tick() << "/" << replay.recorded_ticks() << std::flush;
    }
    replay.finish();
    log.write_metrics(log.metrics().judge_end(), 0);
    node.finish(replay.tick(), {{"ticks_replayed", replay.tick()}}, "auv/state or auv/target", state_writer,
                target_writer);
    for (const auto& c : children) c->stop(10s);
    if (!cli.flag("quiet")) std::cerr << "\n";
    const bool same = replay.comparison().identical();
    std::cout << "auv_replay: " << replay.comparison().report() << "\n";
    if (!failure && auv::stop_requested() && !ticks.done() && !ended) failure = "interrupted (SIGINT or SIGTERM)";
    if (failure) std::cerr << "auv_replay: the replay could not go on: " << *failure << "\n";
    if (failure) return auv::kExitFailure;
    std::cout << "auv_replay: replayed flight in " << out
              << (same ? "" : " (plot: scripts/plot_mission.py " + out + " --compare " + results + ")") << "\n";
    return same ? auv::kExitOk : auv::kExitDifferent;
  } catch (const std::exception& e) {
    std::cerr << "auv_replay: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

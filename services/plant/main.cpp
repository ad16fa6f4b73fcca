// auv_plant: the simulated vehicle as a DDS process. Each tick it publishes the state and the sonar
// contact, waits for the tick's rudder command and integrates one sample period, by the rules of
// VehicleTicks and PlantLogic (shared with auv_sim). The one source of its vehicle's state: it refuses
// to start beside another, and it aborts the mission when the loop cannot run (start-up, stall, state).
#include <algorithm>
#include <chrono>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "auv/common/loop_node.hpp"
#include "plant_info.hpp"
#include "plant_logic.hpp"
#include "vehicle_ticks.hpp"

using namespace std::chrono_literals;

namespace {

// --timing FILE: per tick, when state(k) was first published and when rudder(k) was taken.
struct TickTimes {
  std::uint64_t seq;
  std::int64_t state_pub_ns, rudder_rx_ns;
};
void write_timing(const std::string& file, const std::vector<TickTimes>& timing) {
  std::string csv = "seq,state_pub_mono_ns,rudder_rx_mono_ns\n";
  for (const TickTimes& t : timing)
    csv += std::to_string(t.seq) + "," + std::to_string(t.state_pub_ns) + "," + std::to_string(t.rudder_rx_ns) + "\n";
  auv::write_file_atomically(file, csv);
}

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = auv::plant_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  auv::NodeSetup setup = auv::setup_node(cli, info.name);
  auv::apply_clock_option(cli, setup.mission);
  const auv::MissionConfig& mission = setup.mission;
  const std::optional<std::string> timing_file = cli.value("timing");
  std::vector<TickTimes> timing;
  auv::install_stop_handlers();
  try {
    auv::LoopNode node(setup, info.name);
    if (auv::restarted_plant_refuses(node.participant(), node.health(), node.program(), mission.vehicle_id,
                                     std::min<std::chrono::milliseconds>(setup.startup_timeout, 2s),
                                     setup.with_recorder, setup.expected_peers))
      return auv::kExitRefused;
    auv::dds::Writer<auv::msg::VehicleState> state_writer(node.participant());
    auv::dds::Writer<auv::msg::TargetContact> target_writer(node.participant());
    // Only this vehicle's auv_mpc commands its rudder, and only its auv_guidance ends its mission.
    auv::AdmittedReader<auv::msg::RudderCommand> rudder(node, {"auv_mpc"}, "a rudder command");
    auv::AdmittedReader<auv::msg::HeadingReference> refs(
        node, {"auv_guidance"}, [](const auv::msg::HeadingReference& r) {
          return r.mission_complete() ? "a heading reference saying the mission is complete" : "a heading reference";
        });
    auv::plant::PlantLogic plant(mission, rudder.reader().deadline_s());
    const auv::VehicleSideLinks loop(state_writer, target_writer, rudder.reader(), setup.with_recorder);
    auv::plant::VehicleTicks ticks(auv::plant::plant_tick_rules(mission, 1e-3 * setup.startup_timeout.count()),
                                   [&loop] { return loop.text(); });
    std::uint64_t dropped_seen = 0;  // rudder commands dropped before take(), as last told to ticks
    const auto counters = [&] {
      auv::Counters c = plant.counters(ticks.missed());
      c.insert(c.end(), {{"periods_skipped", ticks.periods_skipped()},
                         {"flooded_ticks", ticks.flooded_ticks()},
                         {"rudder_deadline_misses", rudder.reader().deadline_misses()},
                         {"commands_not_from_mpc", rudder.rejected()},
                         {"samples_overflowed", rudder.reader().overflowed() + refs.reader().overflowed()},
                         {"refs_not_from_guidance", refs.rejected()}});
      return c;
    };
    const auto names = [&](std::uint64_t w) { return rudder.reader().writer_participant(w); };

    // Start gate: every reader of our topics must be matched, or tick 0 may not reach it (only the
    // loop's own are required: without the recorder the flight goes on, unrecorded, and says so).
    std::string gate_warning;
    const std::string gate = loop.start_gate(state_writer, target_writer, setup.startup_timeout, &gate_warning);
    if (auv::stop_requested()) return auv::kExitOk;
    if (auv::VehicleSideGuard(node.participant(), mission.vehicle_id).refuse(info.name, setup.expected_peers))
      return auv::kExitRefused;
    if (!gate.empty()) return node.abort(auv::abort_note(0, "startup", gate));
    if (!gate_warning.empty()) node.health().warn(0, "startup", gate_warning);

    // The handshake (VehicleTicks): a writer matched with a reader does not mean the reader has
    // matched it back (the first sample then waits 50-150 ms for a heartbeat), so tick 0 goes out,
    // every reader acknowledges it (no re-sends meanwhile: each would be one more to acknowledge),
    // and the mission starts when the loop has closed on it.
    std::optional<auv::msg::RudderCommand> answer;
    std::uint64_t answer_writer = 0;
    auv::LockstepAckWindow ack_window(mission.clock == auv::ClockMode::kLockstep);
    const auto act = [&](const auv::plant::TickActions& a) {
      if (a.fly || a.fly_missing) {
        if (const std::string fault = plant.advance(a.fly ? &*answer : nullptr, answer_writer); !fault.empty())
          return node.abort(auv::abort_note(plant.seq(), "non_finite_state", fault));
        answer.reset();
      }
      // A new tick on the mission clock (not the handshake's tick 0, not a re-send).
      const bool new_tick = a.publish && !a.resend && ticks.mission_start_s();
      if (new_tick) ack_window.before_tick(state_writer, plant.seq());
      if (new_tick && timing_file) timing.push_back({plant.seq(), auv::monotonic_ns(), 0});
      if (a.publish) {
        state_writer.write(plant.state());
        target_writer.write(plant.contact());
      }
      if (new_tick) node.health().publish_counters(plant.seq(), counters());
      for (const auv::Note& n : a.notes)  // in order: a warning before the abort it leads to is said too
        if (n.abort()) return node.abort(n);
        else node.health().say(n);
      return 0;
    };
    act(ticks.start(auv::monotonic_s()));
    const auto until = std::chrono::steady_clock::now() + setup.startup_timeout;
    while (!auv::stop_requested() && std::chrono::steady_clock::now() < until &&
           !(state_writer.wait_for_acknowledgments(100ms) && target_writer.wait_for_acknowledgments(100ms))) {
    }
    std::cerr << "auv_plant: flying " << mission.name << " (" << mission.ticks << " ticks, "
              << auv::to_string(mission.clock) << " clock, domain " << setup.dds.domain_id << ")" << std::endl;
    while (!auv::stop_requested() && !ticks.done()) {
      node.signal().wait_until(auv::wake_at(ticks.next_event_s(), 1000ms));  // a stop notifies it too
      while (auto r = refs.take())
        if (r->msg.vehicle_id() == mission.vehicle_id && r->msg.mission_complete()) ticks.complete_at(r->msg.seq());
      const auto commanding = plant.commanding_writer();
      if (const auto gone = plant.check_commanding_writer(!commanding || rudder.reader().writer_live(*commanding)))
        node.health().say(*gone);
      while (auto s = rudder.take()) {
        const auto taken = plant.take(s->msg, auv::dds::writer_id(s->writer), names);
        if (taken.note) node.health().say(*taken.note);
        if (taken.verdict == auv::plant::CommandVerdict::kFailsafeCommand) ticks.failsafe_offered(s->msg.seq());
        if (taken.intruder) ticks.command_dropped();
        if (taken.verdict != auv::plant::CommandVerdict::kAccepted || !ticks.awaiting_answer()) continue;
        answer = s->msg;
        answer_writer = auv::dds::writer_id(s->writer);
        if (timing_file && !timing.empty() && ticks.phase() == auv::plant::VehicleTicks::Phase::kWaiting)
          timing.back().rudder_rx_ns = auv::monotonic_ns();
        if (const int code = act(ticks.answered(auv::monotonic_s()))) return code;
      }
      // Commands dropped before the plant saw them count too: from a writer not admitted (the
      // reader's rule), or past a writer's share of the reader's queue (overflowed).
      if (const std::uint64_t seen = rudder.rejected() + rudder.reader().overflowed(); seen > dropped_seen) {
        ticks.command_dropped(seen - dropped_seen);
        dropped_seen = seen;
      }
      if (const int code = act(ticks.on_time(auv::monotonic_s()))) return code;
    }
    if (ticks.completed_at() && *ticks.completed_at() + 1 < mission.ticks)
      std::cerr << "auv_plant: mission complete at tick " << *ticks.completed_at() << " (guidance)" << std::endl;
    node.finish(plant.seq(), counters(), "auv/state or auv/target", state_writer, target_writer);
    std::cerr << "auv_plant: " << plant.seq() << " ticks flown, " << plant.failsafe_ticks() << " failsafe ticks, "
              << plant.rejected() << " invalid commands, " << rudder.reader().deadline_misses()
              << " rudder deadline misses";
    if (mission.clock == auv::ClockMode::kRealtime)
      std::cerr << ", max tick lateness " << static_cast<long long>(1e6 * ticks.max_lateness_s()) << " us";
    std::cerr << std::endl;
    if (timing_file) write_timing(*timing_file, timing);
    // Stay on the bus until stopped, so readers keep the last state and the run ends cleanly.
    while (!auv::stop_requested()) node.signal().wait_until(std::chrono::steady_clock::now() + 1000ms);
    return auv::kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "auv_plant: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

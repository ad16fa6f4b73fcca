// auv_plant: the simulated vehicle as a DDS process. Each tick it publishes the vehicle state and
// the sonar contact, waits for that tick's rudder command, and integrates one sample period.
// Lockstep: the next tick starts when the command arrives. Realtime: ticks on the monotonic clock.
// It is the one source of its vehicle's state: it refuses to start when another vehicle side flies
// that vehicle or a flight of it is in progress, and it ends the mission (aborted, with the reason
// on auv/event) when the loop cannot run: a failed start-up, a stall, a state it cannot fly on.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "auv/common/angles.hpp"
#include "auv/common/health.hpp"
#include "auv/common/node.hpp"
#include "auv/common/runtime.hpp"
#include "auv/common/vehicle_side.hpp"
#include "plant_logic.hpp"
#include "plant_info.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr int kExitAborted = 4;
constexpr int kExitRefused = 5;

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = auv::plant_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  auv::NodeSetup setup = auv::setup_node(cli, info.name);
  auv::apply_clock_option(cli, setup.mission);
  const auv::MissionConfig& mission = setup.mission;
  // --timing: when state(k) was first published and when rudder(k) was taken (benchmarks only).
  const std::optional<std::string> timing_file = cli.value("timing");
  struct TickTimes {
    std::uint64_t seq;
    std::int64_t state_pub_ns, rudder_rx_ns;
  };
  std::vector<TickTimes> timing;
  if (timing_file) timing.reserve(mission.ticks);
  auv::install_stop_handlers();
  try {
    auv::dds::Participant participant(setup.dds, "auv_plant");
    auv::Health health(participant, info.name, mission.vehicle_id, mission.sample_period_s);
    auto abort_mission = [&](std::uint64_t seq, const std::string& code, const std::string& why) {
      health.abort(seq, code, why);
      health.flush(2s);  // the recorder must hear why before this process is gone
      return kExitAborted;
    };

    // One source of truth per vehicle: look before writing anything.
    auv::VehicleSideGuard guard(participant, mission.vehicle_id);
    // Guidance and the MPC of a flight in progress are discovered in milliseconds; 2 s is ample.
    const std::string in_progress = guard.flight_in_progress(std::min<std::chrono::milliseconds>(setup.startup_timeout, 2s), 150ms);
    if (guard.refuse(info.name)) return kExitRefused;
    if (!in_progress.empty()) {
      // Its vehicle side is gone (else it would have been named above): the flight cannot go on,
      // and flying it again from tick 0 would splice two flights into one log.
      std::cerr << "auv_plant: refusing to start: " << in_progress << std::endl;
      health.abort(0, "restart_refused",
                   "a restarted auv_plant refused to fly vehicle " + std::to_string(mission.vehicle_id) + " again from "
                   "tick 0 (" + in_progress + "); the simulated vehicle's state was lost with the plant");
      health.flush(2s);
      return kExitRefused;
    }

    auv::dds::Signal signal;
    auv::dds::Writer<auv::msg::VehicleState> state_writer(participant);
    auv::dds::Writer<auv::msg::TargetContact> target_writer(participant);
    auv::dds::Reader<auv::msg::RudderCommand> rudder_reader(participant, signal);
    // Guidance says when the mission is complete (the last waypoint accepted, or the last tick):
    // the flight ends there, whatever ticks the mission file still allows.
    auv::dds::Reader<auv::msg::HeadingReference> ref_reader(participant, signal);
    // Only this vehicle's auv_guidance says so: another writer's reference ends nothing. Likewise
    // only its auv_mpc commands the rudder.
    auv::AnnouncedWriters guidance(participant, {"auv_guidance"}, mission.vehicle_id);
    auv::AnnouncedWriters mpc(participant, {"auv_mpc"}, mission.vehicle_id);
    std::optional<std::uint64_t> complete_at;
    auto check_complete = [&] {
      while (auto sample = ref_reader.take_sample()) {
        const auv::msg::HeadingReference& r = sample->msg;
        if (!guidance.admits(sample->writer, health, r.seq(),
                             r.mission_complete() ? "a heading reference saying the mission is complete" : "a heading reference"))
          continue;
        if (r.vehicle_id() == mission.vehicle_id && r.mission_complete() && (!complete_at || r.seq() < *complete_at))
          complete_at = r.seq();
      }
    };
    auv::plant::PlantLogic plant(mission, rudder_reader.deadline_s());
    const auv::VehicleSideLinks loop(state_writer, target_writer, rudder_reader, setup.with_recorder);
    auto links = [&] { return loop.text(); };
    std::uint64_t stale = 0, future = 0, foreign = 0, mpc_failsafe = 0, missed = 0, second_writer = 0,
                  writer_changes = 0;
    auto counters = [&] {
      return auv::Health::Counters{{"ticks_flown", plant.seq()},
                                   {"failsafe_ticks", plant.failsafe_ticks()},
                                   {"missed_commands", missed},
                                   {"rejected_invalid_commands", plant.rejected()},
                                   {"stale_commands", stale},
                                   {"future_commands", future},
                                   {"foreign_commands", foreign},
                                   {"mpc_failsafe_commands", mpc_failsafe},
                                   {"second_writer_commands", second_writer},
                                   {"commanding_writer_changes", writer_changes},
                                   {"rudder_deadline_misses", rudder_reader.deadline_misses()},
                                   {"commands_not_from_mpc", mpc.rejected()},
                                   {"refs_not_from_guidance", guidance.rejected()}};
    };
    // Takes the commands that arrived; the one that answers the tick (and its writer), and every
    // other named for what it is. The commanding writer gone (an MPC killed: its liveliness lost
    // within 1 s), the next to answer takes over, said once.
    std::uint64_t answer_writer = 0;
    std::optional<std::uint64_t> only_failsafe_for;  // the tick for which the MPC sent its failsafe command
    auto take_commands = [&]() -> std::optional<auv::msg::RudderCommand> {
      if (const auto w = plant.commanding_writer(); w && !rudder_reader.writer_live(*w)) {
        plant.release_writer();
        ++writer_changes;
        health.warn(plant.seq(), "commanding_writer_gone", "the writer of auv/rudder commanding vehicle " +
                                                               std::to_string(mission.vehicle_id) + " is gone; the next to "
                                                               "answer takes over");
      }
      std::optional<auv::msg::RudderCommand> answer;
      while (auto sample = rudder_reader.take_sample()) {
        const auv::msg::RudderCommand* m = &sample->msg;
        if (!mpc.admits(sample->writer, health, m->seq(), "a rudder command")) continue;
        const std::uint64_t writer = auv::dds::writer_id(sample->writer);
        const auto v = plant.verdict(*m, writer);
        const std::string tick = std::to_string(m->seq());
        switch (v) {
          case auv::plant::CommandVerdict::kAccepted:
            answer = *m;
            answer_writer = writer;
            break;
          case auv::plant::CommandVerdict::kSecondWriter:
            ++second_writer;
            health.warn(plant.seq(), "second_writer",
                        "did not apply a command for tick " + tick + " from a second writer of auv/rudder (" +
                            rudder_reader.writer_participant(writer) + "): vehicle " + std::to_string(mission.vehicle_id) +
                            " is commanded by " + rudder_reader.writer_participant(*plant.commanding_writer()));
            break;
          case auv::plant::CommandVerdict::kPastTick:
            ++stale;  // a repeat of an answered tick is normal; a flood of them is worth a line
            if (m->seq() + 1 < plant.seq())
              health.warn(plant.seq(), "stale_command",
                          "dropped a command for past tick " + tick + " (stale) at tick " + std::to_string(plant.seq()));
            break;
          case auv::plant::CommandVerdict::kFutureTick:
            ++future;
            health.warn(plant.seq(), "future_command", "dropped a command for tick " + tick + ", not yet started (at tick " +
                                                           std::to_string(plant.seq()) + ")");
            break;
          case auv::plant::CommandVerdict::kOtherVehicle:
            ++foreign;
            health.warn(plant.seq(), "foreign_command", "dropped a command for vehicle " + std::to_string(m->vehicle_id()));
            break;
          case auv::plant::CommandVerdict::kInvalidValue:
            health.warn(plant.seq(), "invalid_command", "rejected " + std::string(auv::plant::describe(v)) + " for tick " + tick);
            break;
          case auv::plant::CommandVerdict::kFailsafeCommand:
            ++mpc_failsafe;
            only_failsafe_for = m->seq();
            health.warn(plant.seq(), "failsafe_command",
                        "tick " + tick + ": the MPC sent its failsafe command (its inputs were late); waiting for its "
                        "real answer" + (mission.clock == auv::ClockMode::kRealtime ? " until the tick's deadline" : ""));
            break;
        }
      }
      return answer;
    };

    // Start gate: every reader of our topics must be matched, or tick 0 may not reach it (only the
    // loop's own are required: without the recorder the flight goes on, unrecorded, and says so).
    std::string gate_warning;
    const std::string gate = loop.start_gate(state_writer, target_writer, setup.startup_timeout, &gate_warning);
    if (auv::stop_requested()) return auv::kExitOk;
    if (guard.refuse(info.name)) return kExitRefused;
    if (!gate.empty()) return abort_mission(0, "startup", gate);
    if (!gate_warning.empty()) health.warn(0, "startup", gate_warning);
    // A writer that has matched a reader does not mean the reader has matched it back yet: the
    // first sample on such a path waits for a heartbeat to be repaired (50-150 ms seen, on any hop).
    // So tick 0 goes out once before the mission starts, and the mission starts when every reader
    // has acknowledged it and the loop has closed on it (rudder(0) is back): every path is then open.
    // A repeated tick is answered the same, so the repeat at tick 0 changes nothing.
    // While the loop has not closed, tick 0 is re-sent every 250 ms (as lockstep does): on a lossy
    // link the acknowledgments can take seconds, and in that silence the MPC calls the vehicle
    // missing and sends a failsafe for tick 1, which replaces rudder(0) in our depth-1 reader; it
    // answers tick 0 again only to a fresh state(0). (Seen at 20 % loss: the loop never closed.)
    // Not while waiting for acknowledgments: each re-send would be one more sample to acknowledge.
    const auto send_tick0 = [&] {
      state_writer.write(plant.state());
      target_writer.write(plant.contact());
    };
    send_tick0();
    const auto handshake_until = Clock::now() + setup.startup_timeout;
    auto resend_at = Clock::now() + 250ms;
    const auto resend_when_due = [&] {
      if (Clock::now() < resend_at) return;
      send_tick0();
      resend_at = Clock::now() + 250ms;
    };
    while (!auv::stop_requested() && Clock::now() < handshake_until &&
           !(state_writer.wait_for_acknowledgments(100ms) && target_writer.wait_for_acknowledgments(100ms))) {
    }
    bool loop_closed = false;
    while (!auv::stop_requested() && !loop_closed && Clock::now() < handshake_until) {
      signal.wait_until(std::min({handshake_until, Clock::now() + 100ms, resend_at}));
      loop_closed = take_commands().has_value();
      if (!loop_closed) resend_when_due();
    }
    if (auv::stop_requested()) return auv::kExitOk;
    if (!loop_closed)
      return abort_mission(0, "startup", "start-up: the loop did not close: no auv/rudder for tick 0 within " +
                                             std::to_string(setup.startup_timeout.count() / 1000) + " s (is auv/state "
                                             "reaching the MPC, and its commands coming back?): " + links());
    const std::int64_t tick0_ns = auv::monotonic_ns();  // the mission clock starts with every path open

    const bool realtime = mission.clock == auv::ClockMode::kRealtime;
    const auto period = std::chrono::nanoseconds(static_cast<std::int64_t>(mission.sample_period_s * 1e9));
    const auto stall = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(mission.stall_timeout_s));
    auv::PeriodicClock clock(tick0_ns, period.count());
    auv::LockstepAckWindow ack_window(!realtime);
    std::cerr << "auv_plant: flying " << mission.name << " (" << mission.ticks << " ticks, "
              << auv::to_string(mission.clock) << " clock, domain " << setup.dds.domain_id << ")"
              << std::endl;

    auto last_command_at = Clock::now();  // realtime: when a valid command last closed a tick
    while (!auv::stop_requested() && plant.seq() < mission.ticks) {
      if (realtime) clock.sleep_until_tick(plant.seq());
      ack_window.before_tick(state_writer, plant.seq());
      const auv::msg::VehicleState state = plant.state();
      const auv::msg::TargetContact contact = plant.contact();
      if (timing_file) timing.push_back({plant.seq(), auv::monotonic_ns(), 0});
      state_writer.write(state);
      target_writer.write(contact);
      health.publish_counters(plant.seq(), counters());

      // Wait for this tick's command: realtime until just before the next tick is due, lockstep
      // for as long as it takes up to the stall timeout (state re-sent every 250 ms, and each
      // second a line saying what is missing).
      const auto started = Clock::now();
      const auto until = realtime
          ? started + std::chrono::nanoseconds(clock.tick_time_ns(plant.seq() + 1) - auv::monotonic_ns()) - 2ms
          : started + stall;
      auto resend_at = started + 250ms, report_at = started + 1s;
      std::optional<auv::msg::RudderCommand> cmd;
      while (!cmd && !auv::stop_requested()) {
        cmd = take_commands();
        if (cmd) {
          if (timing_file) timing.back().rudder_rx_ns = auv::monotonic_ns();
          break;
        }
        const auto t = Clock::now();
        if (t >= until) break;
        if (!realtime && t >= resend_at) {
          state_writer.write(state);
          target_writer.write(contact);
          resend_at = t + 250ms;
        }
        if (!realtime && t >= report_at) {
          const auto waited = std::chrono::duration_cast<std::chrono::seconds>(t - started).count();
          health.warn(plant.seq(), "waiting", "tick " + std::to_string(plant.seq()) + ": no auv/rudder for it for " +
                                                  std::to_string(waited) + " s (lockstep waits); " + links());
          report_at = t + 1s;
        }
        signal.wait_until(std::min({until, realtime ? until : resend_at, realtime ? until : report_at}));
      }
      if (auv::stop_requested()) break;
      if (!cmd && !realtime)
        return abort_mission(plant.seq(), "stall", "stall: no auv/rudder for tick " + std::to_string(plant.seq()) +
                                                        " within mission.stall_timeout_s = " +
                                                        std::to_string(static_cast<int>(mission.stall_timeout_s)) +
                                                        " s (lockstep): " + links());
      if (cmd) {
        last_command_at = Clock::now();
      } else {
        ++missed;
        health.warn(plant.seq(), "missed", "no rudder command for tick " + std::to_string(plant.seq()) + " in time" +
                                               (only_failsafe_for == plant.seq() ? " (only the MPC's failsafe command)" : ""));
        if (Clock::now() - last_command_at > stall)
          return abort_mission(plant.seq(), "stall", "stall: no valid rudder command for " +
                                                          std::to_string(static_cast<int>(mission.stall_timeout_s)) +
                                                          " s (mission.stall_timeout_s, realtime, rudder neutral): " + links());
      }
      const std::uint64_t flown = plant.seq();
      if (const std::string fault = plant.advance(cmd ? &*cmd : nullptr, answer_writer); !fault.empty())
        return abort_mission(plant.seq(), "non_finite_state", fault);
      check_complete();
      if (complete_at && *complete_at <= flown) {
        std::cerr << "auv_plant: mission complete at tick " << *complete_at << " (guidance)" << std::endl;
        break;
      }
    }
    health.publish_counters(plant.seq(), counters(), auv::Health::Counting::kFinal);
    // Every reader gets the end of the flight before the writers go (bounded: a reader of a process
    // that is gone stays matched until its participant lease expires).
    if (!auv::dds::flush_writers(2s, state_writer, target_writer))
      std::cerr << "auv_plant: a reader of auv/state or auv/target had not acknowledged the flight's end within 2 s"
                << std::endl;
    health.flush(1s);
    std::cerr << "auv_plant: " << plant.seq() << " ticks flown, " << plant.failsafe_ticks()
              << " failsafe ticks, " << plant.rejected() << " invalid commands, " << stale << " stale, " << future
              << " for future ticks, " << rudder_reader.deadline_misses() << " rudder deadline misses";
    if (realtime) std::cerr << ", max tick lateness " << clock.max_lateness_ns() / 1000 << " us";
    std::cerr << std::endl;
    if (timing_file) {
      std::string csv = "seq,state_pub_mono_ns,rudder_rx_mono_ns\n";
      for (const TickTimes& t : timing)
        csv += std::to_string(t.seq) + "," + std::to_string(t.state_pub_ns) + "," + std::to_string(t.rudder_rx_ns) + "\n";
      auv::write_file_atomically(*timing_file, csv);
    }
    // Stay on the bus until stopped, so readers keep the last state and the run ends cleanly.
    while (!auv::stop_requested()) signal.wait_until(Clock::now() + 100ms);
    return auv::kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "auv_plant: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

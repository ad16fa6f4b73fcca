// auv_mpc: the GA-optimised MPC as a DDS process. Event-driven: when the state and the heading
// reference of the same tick are in, it solves paper Eq. 16 and publishes that tick's rudder command.
#include <chrono>
#include <iostream>
#include <optional>

#include "auv/common/config_reader.hpp"
#include "auv/common/health.hpp"
#include "auv/common/node.hpp"
#include "auv/common/runtime.hpp"
#include "auv/common/vehicle_side.hpp"
#include "mpc_controller.hpp"
#include "mpc_logic.hpp"
#include "mpc_info.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = auv::mpc_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  const auv::NodeSetup setup = auv::setup_node(cli, info.name);
  try {
    auv::mpc::check_ga_budget(setup.mission);
  } catch (const auv::ConfigError& e) {
    std::cerr << info.name << ": configuration error: " << e.what() << std::endl;
    return auv::kExitConfigError;
  }
  auv::install_stop_handlers();
  const auv::MissionConfig& mission = setup.mission;
  try {
    auv::dds::Participant participant(setup.dds, "auv_mpc");
    auv::Health health(participant, info.name, mission.vehicle_id, mission.sample_period_s);
    auv::dds::Signal signal;
    auv::dds::Reader<auv::msg::VehicleState> state_reader(participant, signal);
    auv::dds::Reader<auv::msg::HeadingReference> ref_reader(participant, signal);
    auv::dds::Writer<auv::msg::RudderCommand> rudder_writer(participant);
    auv::mpc::MpcLogic mpc(mission);
    if (!auv::wait_for_readers(rudder_writer, setup.with_recorder ? 2 : 1, setup.startup_timeout))
      health.warn(0, "startup", "not every reader of auv/rudder is there after the start-up timeout: " +
                                    auv::matched_text(rudder_writer.matched_participants(), {"auv_plant", "auv_recorder"}));
    // One auv_mpc per vehicle: a second one (another launch of the same vehicle) must not answer.
    if (auv::refuse_second_instance(participant, "auv_mpc", mission.vehicle_id)) return 5;
    const auto deadline = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(state_reader.deadline_s()));

    std::optional<auv::msg::VehicleState> state;
    std::optional<auv::msg::HeadingReference> ref;
    std::optional<auv::msg::RudderCommand> answered;
    auto last_progress = Clock::now();  // last time a tick was answered or an input arrived
    auto last_state_at = Clock::now();  // last state sample of any tick (the lockstep re-sends count)
    auto last_missing_failsafe = Clock::now();
    std::uint64_t failsafes = 0, vehicle_missing_events = 0;
    auv::StateWentBack went_back;
    // Only this vehicle's processes count: a state from its plant or bridge, a reference from its guidance.
    auv::AnnouncedWriters vehicle_side(participant, auv::AnnouncedWriters::vehicle_sides(), mission.vehicle_id);
    auv::AnnouncedWriters guidance(participant, {"auv_guidance"}, mission.vehicle_id);
    bool vehicle_missing = false;
    const auto counters = [&] {
      return auv::Health::Counters{{"ticks_answered", answered && !answered->failsafe() ? answered->seq() + 1 : 0},
                                   {"failsafe_commands", failsafes},
                                   {"vehicle_missing_events", vehicle_missing_events},
                                   {"rejected_samples", mpc.rejected()},
                                   {"states_gone_back", went_back.count()},
                                   {"samples_not_from_vehicle_side", vehicle_side.rejected()},
                                   {"refs_not_from_guidance", guidance.rejected()}};
    };
    // One step: take what arrived, answer the tick if its state and reference are in, else (after a
    // deadline) the failsafe; the main loop's period is the watchdog's (see ListenerStepper).
    auv::ListenerStepper stepper({&state_reader, &ref_reader}, [&] {
      bool fresh_state = false;
      while (auto sample = state_reader.take_sample()) {
        const auv::msg::VehicleState* s = &sample->msg;
        if (!vehicle_side.admits(sample->writer, health, s->seq(), "a state")) continue;
        if (const std::string why = mpc.why_rejected(*s); !why.empty()) {
          health.warn(s->seq(), "rejected_state", "rejected a state sample of tick " + std::to_string(s->seq()) + ": " + why);
          continue;
        }
        last_state_at = Clock::now();
        if (went_back.check(health, s->seq(), answered ? std::optional<std::uint64_t>(answered->seq()) : std::nullopt))
          continue;  // a second flight of this vehicle: not ours to answer
        if (!state && s->seq() > 0 && (mission.mpc.ga.warm_start || mission.mpc.offset_free.enabled))
          health.warn(s->seq(), "joined_mid_flight", "joined the flight at tick " + std::to_string(s->seq()) +
                                                         ": the warm start and the offset-free estimate start afresh");
        if (!state || s->seq() != state->seq()) last_progress = Clock::now();
        state = *s;
        fresh_state = true;
        vehicle_missing = false;
      }
      while (auto sample = ref_reader.take_sample()) {
        const auv::msg::HeadingReference* r = &sample->msg;
        if (!guidance.admits(sample->writer, health, r->seq(), "a heading reference")) continue;
        if (const std::string why = mpc.why_rejected(*r); !why.empty()) {
          health.warn(r->seq(), "rejected_ref", "rejected a heading reference of tick " + std::to_string(r->seq()) + ": " + why);
          continue;
        }
        ref = *r;
      }
      health.publish_counters(state ? state->seq() : 0, counters());
      if (!state) return;
      const auto now = Clock::now();
      // No state at all for a deadline mid-mission: the vehicle side is gone. Say so, and command
      // neutral (failsafe) for the tick that should have come, once per deadline.
      if (state->seq() + 1 < mission.ticks && now - last_state_at > deadline && now - last_missing_failsafe > deadline) {
        if (!vehicle_missing) {
          ++vehicle_missing_events;
          health.warn(state->seq(), "vehicle_missing",
                      "no auv/state for " + std::to_string(static_cast<int>(1000 * state_reader.deadline_s())) +
                          " ms after tick " + std::to_string(state->seq()) +
                          ": the vehicle side (auv_plant or auv_bridge) is missing; neutral rudder (failsafe)");
        }
        vehicle_missing = true;
        rudder_writer.write(mpc.failsafe(state->seq() + 1));
        ++failsafes;
        last_missing_failsafe = now;
        // The mission may be ending: say it now.
        health.publish_counters(state->seq(), counters(), auv::Health::Counting::kNow);
        return;
      }
      if (answered && answered->seq() == state->seq() && !answered->failsafe()) {
        if (fresh_state) rudder_writer.write(*answered);  // the plant asks again: same answer
        return;
      }
      if (ref && ref->seq() == state->seq()) {
        answered = mpc.step(*state, *ref);
        rudder_writer.write(*answered);
        last_progress = now;
        if (ref->mission_complete())  // the final ones
          health.publish_counters(answered->seq(), counters(), auv::Health::Counting::kFinal);
        return;
      }
      // Inputs of the tick in hand are missing: after one deadline, the neutral failsafe command.
      if (now - last_progress > deadline) {
        answered = mpc.failsafe(state->seq());
        rudder_writer.write(*answered);
        ++failsafes;
        last_progress = now;
        health.warn(state->seq(), "failsafe", "no heading reference for tick " + std::to_string(state->seq()) +
                                                  " within the deadline: neutral rudder (failsafe)");
      }
    });
    stepper.run_until_stopped(signal, 50ms);  // the failsafe watchdog's granularity
    health.publish_counters(state ? state->seq() : 0, counters(), auv::Health::Counting::kFinal);
    if (!auv::dds::flush_writers(2s, rudder_writer))  // a reader behind gets the last commands
      std::cerr << "auv_mpc: a reader of auv/rudder had not acknowledged the last commands within 2 s" << std::endl;
    health.flush(1s);
    std::cerr << "auv_mpc: stopped after tick " << (answered ? std::to_string(answered->seq()) : std::string("none"))
              << ", " << failsafes << " failsafe commands, " << mpc.rejected() << " rejected samples" << std::endl;
    return auv::kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "auv_mpc: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

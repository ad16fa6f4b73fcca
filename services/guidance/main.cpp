// auv_guidance: the guidance law as a DDS process. Event-driven: when the state and (for pursuit)
// the target contact of the same tick are in, it publishes that tick's heading reference.
#include <chrono>
#include <iostream>
#include <optional>

#include "auv/common/health.hpp"
#include "auv/common/node.hpp"
#include "auv/common/runtime.hpp"
#include "auv/common/vehicle_side.hpp"
#include "guidance_logic.hpp"
#include "guidance_info.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = auv::guidance_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  const auv::NodeSetup setup = auv::setup_node(cli, info.name);
  const auv::MissionConfig& mission = setup.mission;
  auv::install_stop_handlers();
  try {
    auv::dds::Participant participant(setup.dds, "auv_guidance");
    auv::Health health(participant, info.name, mission.vehicle_id, mission.sample_period_s);
    auv::dds::Signal signal;
    auv::dds::Reader<auv::msg::VehicleState> state_reader(participant, signal);
    auv::dds::Reader<auv::msg::TargetContact> target_reader(participant, signal);
    auv::dds::Writer<auv::msg::HeadingReference> ref_writer(participant);
    auv::guidance::GuidanceLogic guidance(mission);
    if (!auv::wait_for_readers(ref_writer, setup.with_recorder ? 2 : 1, setup.startup_timeout))
      health.warn(0, "startup", "not every reader of auv/heading_ref is there after the start-up timeout: " +
                                    auv::matched_text(ref_writer.matched_participants(), {"auv_mpc", "auv_recorder"}));
    // One auv_guidance per vehicle: a second one (another launch of the same vehicle) must not answer.
    if (auv::refuse_second_instance(participant, "auv_guidance", mission.vehicle_id)) return 5;
    const auto deadline = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(state_reader.deadline_s()));

    std::optional<auv::msg::VehicleState> state;
    std::optional<auv::msg::TargetContact> contact;
    std::optional<auv::msg::HeadingReference> answered;  // the last reference published
    auto last_state_at = Clock::now();
    bool vehicle_missing = false;
    std::uint64_t vehicle_missing_events = 0;
    auv::StateWentBack went_back;
    // Only this vehicle's plant or bridge says where it is and what its sonar sees.
    auv::AnnouncedWriters vehicle_side(participant, auv::AnnouncedWriters::vehicle_sides(), mission.vehicle_id);
    int exit_code = auv::kExitOk;
    const auto counters = [&] {
      return auv::Health::Counters{{"ticks_answered", answered ? answered->seq() + 1 : 0},
                                   {"rejected_samples", guidance.rejected()},
                                   {"vehicle_missing_events", vehicle_missing_events},
                                   {"states_gone_back", went_back.count()},
                                   {"samples_not_from_vehicle_side", vehicle_side.rejected()}};
    };
    // One step: take what arrived, answer the tick if its inputs are in (see ListenerStepper).
    bool verdict_abort = false;  // the mission ended (sonar, unreachable leg): no tick is answered any more
    auv::ListenerStepper stepper({&state_reader, &target_reader}, [&] {
      if (verdict_abort) return;  // the stop takes a moment to land; meanwhile nothing more flies
      bool fresh_state = false;
      while (auto sample = state_reader.take_sample()) {
        const auv::msg::VehicleState* s = &sample->msg;
        if (!vehicle_side.admits(sample->writer, health, s->seq(), "a state")) continue;
        if (const std::string why = guidance.why_rejected(*s); !why.empty()) {
          health.warn(s->seq(), "rejected_state", "rejected a state sample of tick " + std::to_string(s->seq()) + ": " + why);
          continue;
        }
        last_state_at = Clock::now();
        if (went_back.check(health, s->seq(), answered ? std::optional<std::uint64_t>(answered->seq()) : std::nullopt))
          continue;  // a second flight of this vehicle: not ours to answer
        if (!state && s->seq() > 0) {
          // Joining a flight in progress (a restart): the pursuit laws need no history, waypoint
          // following does (which waypoints are reached), and that record died with the process.
          if (mission.guidance.law == auv::GuidanceLaw::kWaypoints) {
            health.abort(s->seq(), "joined_mid_flight",
                         "auv_guidance joined vehicle " + std::to_string(mission.vehicle_id) + "'s waypoint mission at tick " +
                             std::to_string(s->seq()) + " with no record of the waypoints already reached: it cannot steer "
                             "it on honestly");
            exit_code = 4;
            auv::request_stop();
            return;
          }
          // A seabed cable's line estimate is history too, but one the echoes rebuild within a
          // baseline of travel (the heading held meanwhile, 20 s at most, once the bias is due).
          const bool cable = mission.plant.target.kind == auv::TargetKind::kCable;
          health.warn(s->seq(), "joined_mid_flight", "joined the flight at tick " + std::to_string(s->seq()) +
                                                         (cable ? ": the cable's line estimate starts afresh from the echoes"
                                                          : mission.guidance.law == auv::GuidanceLaw::kPng
                                                              ? ": the PNG reference starts again on the line of sight"
                                                              : ": pure pursuit needs no history"));
        }
        state = *s;
        fresh_state = true;
        vehicle_missing = false;
      }
      while (auto sample = target_reader.take_sample()) {
        const auv::msg::TargetContact* c = &sample->msg;
        if (!vehicle_side.admits(sample->writer, health, c->seq(), "a target contact")) continue;
        if (const std::string why = guidance.why_rejected(*c); !why.empty()) {
          health.warn(c->seq(), "rejected_target", "rejected a target sample of tick " + std::to_string(c->seq()) + ": " + why);
          continue;
        }
        contact = *c;
      }
      health.publish_counters(answered ? answered->seq() : 0, counters());
      if (!state) return;
      // No state at all (not even the lockstep re-sends) for a deadline, mid-mission: the vehicle
      // side is gone. Said once per gap and counted.
      if (!vehicle_missing && state->seq() + 1 < mission.ticks && Clock::now() - last_state_at > deadline) {
        vehicle_missing = true;
        ++vehicle_missing_events;
        health.warn(state->seq(), "vehicle_missing", "no auv/state for " +
                                                         std::to_string(static_cast<int>(1000 * state_reader.deadline_s())) +
                                                         " ms after tick " + std::to_string(state->seq()) +
                                                         ": the vehicle side (auv_plant or auv_bridge) is missing");
        // The mission may be ending: say it now.
        health.publish_counters(state->seq(), counters(), auv::Health::Counting::kNow);
      }
      if (answered && answered->seq() == state->seq()) {
        if (fresh_state) ref_writer.write(*answered);  // the plant asks again: same answer
        return;
      }
      const bool need_contact = guidance.needs_contact();
      if (need_contact && (!contact || contact->seq() != state->seq())) return;
      const auv::msg::HeadingReference ref = guidance.step(*state, need_contact ? &*contact : nullptr);
      const auv::guidance::Verdict& verdict = guidance.verdict();
      if (verdict.kind == auv::guidance::Verdict::Kind::kAbort) {
        // The sonar has lost the cable for good, or the current the waypoint: this tick is not
        // answered and the mission ends, as auv_sim ends it.
        health.abort(state->seq(), verdict.code, verdict.text);
        verdict_abort = true;
        exit_code = 4;
        auv::request_stop();
        return;
      }
      if (verdict.kind == auv::guidance::Verdict::Kind::kWarning) health.warn(state->seq(), verdict.code, verdict.text);
      answered = ref;
      ref_writer.write(*answered);
      if (answered->mission_complete())  // the final ones
        health.publish_counters(answered->seq(), counters(), auv::Health::Counting::kFinal);
    });
    stepper.run_until_stopped(signal, 100ms);
    health.publish_counters(answered ? answered->seq() : 0, counters(), auv::Health::Counting::kFinal);
    if (!auv::dds::flush_writers(2s, ref_writer))  // a reader behind gets the last references
      std::cerr << "auv_guidance: a reader of auv/heading_ref had not acknowledged the last references within 2 s"
                << std::endl;
    health.flush(1s);
    std::cerr << "auv_guidance: stopped after tick " << (answered ? std::to_string(answered->seq()) : std::string("none"))
              << ", " << guidance.rejected() << " rejected samples" << std::endl;
    return exit_code;
  } catch (const std::exception& e) {
    std::cerr << "auv_guidance: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

// auv_guidance: the guidance law as a DDS process. Event-driven: when the state and (for pursuit)
// the target contact of the same tick are in, it publishes that tick's heading reference.
#include <chrono>
#include <iostream>
#include <optional>

#include "auv/common/node.hpp"
#include "auv/common/runtime.hpp"
#include "guidance_logic.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

auv::ProgramInfo program_info() {
  auv::ProgramInfo p;
  p.name = "auv_guidance";
  p.summary = "pure pursuit / PNG with bias and waypoint following (paper section 3.1), as a DDS process";
  p.usage = "auv_guidance MISSION [options]";
  p.description =
      "MISSION is a name in config/missions/ or a path to a mission file. For every tick k whose\n"
      "auv/state (and, for pure pursuit, auv/target) has arrived, publishes auv/heading_ref of seq k.\n"
      "A repeated state(k) gets the same answer again (the plant re-sends while it waits). Without a\n"
      "valid target contact the heading is held. mission_complete is set on the last tick (sample\n"
      "count reached, or last waypoint accepted). Runs until stopped (SIGINT/SIGTERM).\n"
      "Exit codes: 0 stopped, 1 failure, 2 bad configuration.";
  p.interface =
      "auv_guidance\n"
      "  reads  auv/state        auv::msg::VehicleState     profile state_reader\n"
      "  reads  auv/target       auv::msg::TargetContact    profile target_reader (pure pursuit only)\n"
      "  writes auv/heading_ref  auv::msg::HeadingReference profile heading_ref_writer, one per tick\n"
      "  files  MISSION (sections mission, vehicle, guidance)\n";
  p.example = std::string("# auv_guidance reads the sections mission, vehicle and guidance:\n") +
              auv::example_mission_yaml();
  p.options = auv::node_cli_options();
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = program_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  const auv::NodeSetup setup = auv::setup_node(cli, info.name);
  auv::install_stop_handlers();
  auv::RateLimitedLog log(info.name);
  try {
    auv::dds::Participant participant(setup.dds, "auv_guidance");
    auv::dds::Signal signal;
    auv::dds::Reader<auv::msg::VehicleState> state_reader(participant, signal);
    auv::dds::Reader<auv::msg::TargetContact> target_reader(participant, signal);
    auv::dds::Writer<auv::msg::HeadingReference> ref_writer(participant);
    auv::guidance::GuidanceLogic guidance(setup.mission);
    if (!auv::wait_for_readers(ref_writer, setup.with_recorder ? 2 : 1, setup.startup_timeout))
      log.warn("startup", "not every reader of auv/heading_ref is there after the start-up timeout");

    std::optional<auv::msg::VehicleState> state;
    std::optional<auv::msg::TargetContact> contact;
    std::optional<auv::msg::HeadingReference> answered;  // the last reference published
    // One step: take what arrived, answer the tick if its inputs are in (see ListenerStepper).
    auv::ListenerStepper stepper({&state_reader, &target_reader}, [&] {
      bool fresh_state = false;
      while (auto s = state_reader.take()) {
        if (!guidance.valid(*s)) { log.warn("state", "rejected a state sample (NaN/inf or another vehicle)"); continue; }
        state = *s;
        fresh_state = true;
      }
      while (auto c = target_reader.take()) {
        if (!guidance.valid(*c)) { log.warn("target", "rejected a target sample (NaN/inf or another vehicle)"); continue; }
        contact = *c;
      }
      if (!state) return;
      if (answered && answered->seq() == state->seq()) {
        if (fresh_state) ref_writer.write(*answered);  // the plant asks again: same answer
        return;
      }
      const bool need_contact = guidance.needs_contact();
      if (need_contact && (!contact || contact->seq() != state->seq())) return;
      answered = guidance.step(*state, need_contact ? &*contact : nullptr);
      ref_writer.write(*answered);
    });
    stepper.run_until_stopped(signal, 100ms);
    std::cerr << "auv_guidance: stopped after tick " << (answered ? answered->seq() : 0) << ", "
              << guidance.rejected() << " rejected samples" << std::endl;
    return auv::kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "auv_guidance: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

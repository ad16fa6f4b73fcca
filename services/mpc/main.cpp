// auv_mpc: the GA-optimised MPC as a DDS process. Event-driven: when the state and the heading
// reference of the same tick are in, it solves paper Eq. 16 and publishes that tick's rudder command.
#include <chrono>
#include <iostream>
#include <optional>

#include "auv/common/config_reader.hpp"
#include "auv/common/node.hpp"
#include "auv/common/runtime.hpp"
#include "mpc_controller.hpp"
#include "mpc_logic.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

auv::ProgramInfo program_info() {
  auv::ProgramInfo p;
  p.name = "auv_mpc";
  p.summary = "model predictive heading control optimised by a genetic algorithm (paper section 3.2), as a DDS process";
  p.usage = "auv_mpc MISSION [options]";
  p.description =
      "MISSION is a name in config/missions/ or a path to a mission file. For every tick k whose\n"
      "auv/state and auv/heading_ref have both arrived, solves the MPC problem on the 2-state yaw\n"
      "model and publishes auv/rudder of seq k (first move, within the rudder limit, with the cost\n"
      "and the solve time). A repeated state(k) gets the same answer again. If the state or the\n"
      "reference of the tick in hand does not come within the state deadline (1.5 T), publishes the\n"
      "neutral failsafe command (failsafe = true) once per deadline. Runs until stopped.\n"
      "Exit codes: 0 stopped, 1 failure, 2 bad configuration.";
  p.interface =
      "auv_mpc\n"
      "  reads  auv/state        auv::msg::VehicleState     profile state_reader\n"
      "  reads  auv/heading_ref  auv::msg::HeadingReference profile heading_ref_reader\n"
      "  writes auv/rudder       auv::msg::RudderCommand    profile rudder_writer, one per tick\n"
      "  files  MISSION (sections mission, vehicle, mpc) and the yaw-model file it names\n";
  p.example = std::string("# auv_mpc reads the sections mission, vehicle and mpc:\n") +
              auv::example_mission_yaml();
  p.options = auv::node_cli_options();
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = program_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  const auv::NodeSetup setup = auv::setup_node(cli, info.name);
  try {
    auv::mpc::check_ga_budget(setup.mission);
  } catch (const auv::ConfigError& e) {
    std::cerr << info.name << ": configuration error: " << e.what() << std::endl;
    return auv::kExitConfigError;
  }
  auv::install_stop_handlers();
  auv::RateLimitedLog log(info.name);
  try {
    auv::dds::Participant participant(setup.dds, "auv_mpc");
    auv::dds::Signal signal;
    auv::dds::Reader<auv::msg::VehicleState> state_reader(participant, signal);
    auv::dds::Reader<auv::msg::HeadingReference> ref_reader(participant, signal);
    auv::dds::Writer<auv::msg::RudderCommand> rudder_writer(participant);
    auv::mpc::MpcLogic mpc(setup.mission);
    if (!auv::wait_for_readers(rudder_writer, setup.with_recorder ? 2 : 1, setup.startup_timeout))
      log.warn("startup", "not every reader of auv/rudder is there after the start-up timeout");
    const auto deadline = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(state_reader.deadline_s()));

    std::optional<auv::msg::VehicleState> state;
    std::optional<auv::msg::HeadingReference> ref;
    std::optional<auv::msg::RudderCommand> answered;
    auto last_progress = Clock::now();  // last time a tick was answered or an input arrived
    std::uint64_t failsafes = 0;
    // One step: take what arrived, answer the tick if its state and reference are in, else (after a
    // deadline) the failsafe; the main loop's period is the watchdog's (see ListenerStepper).
    auv::ListenerStepper stepper({&state_reader, &ref_reader}, [&] {
      bool fresh_state = false;
      while (auto s = state_reader.take()) {
        if (!mpc.valid(*s)) { log.warn("state", "rejected a state sample (NaN/inf, |r| >= 10 rad/s or another vehicle)"); continue; }
        if (!state || s->seq() != state->seq()) last_progress = Clock::now();
        state = *s;
        fresh_state = true;
      }
      while (auto r = ref_reader.take()) {
        if (!mpc.valid(*r)) { log.warn("ref", "rejected a heading reference (NaN/inf or another vehicle)"); continue; }
        ref = *r;
      }
      if (!state) return;
      if (answered && answered->seq() == state->seq() && !answered->failsafe()) {
        if (fresh_state) rudder_writer.write(*answered);  // the plant asks again: same answer
        return;
      }
      if (ref && ref->seq() == state->seq()) {
        answered = mpc.step(*state, *ref);
        rudder_writer.write(*answered);
        last_progress = Clock::now();
        return;
      }
      // Inputs of the tick in hand are missing: after one deadline, the neutral failsafe command.
      if (Clock::now() - last_progress > deadline) {
        answered = mpc.failsafe(state->seq());
        rudder_writer.write(*answered);
        ++failsafes;
        last_progress = Clock::now();
        log.warn("failsafe", "no state or reference for tick " + std::to_string(state->seq()) +
                                 " within the deadline: neutral rudder (failsafe)");
      }
    });
    stepper.run_until_stopped(signal, 50ms);  // the failsafe watchdog's granularity
    std::cerr << "auv_mpc: stopped after tick " << (answered ? answered->seq() : 0) << ", " << failsafes
              << " failsafe commands, " << mpc.rejected() << " rejected samples" << std::endl;
    return auv::kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "auv_mpc: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

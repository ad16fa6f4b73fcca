// auv_mpc: the GA-optimised MPC as a DDS process. Event-driven: when the state and the heading
// reference of the same tick are in, it solves paper Eq. 16 and publishes that tick's rudder
// command; the answering rules are MpcAnswering's (mpc_logic.hpp), shared with auv_sim.
#include <chrono>
#include <iostream>

#include "auv/common/config_reader.hpp"
#include "auv/common/loop_node.hpp"
#include "mpc_info.hpp"
#include "mpc_logic.hpp"

int main(int argc, char** argv) {
  using namespace std::chrono_literals;
  const auv::ProgramInfo info = auv::mpc_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  const auv::NodeSetup setup = auv::setup_node(cli, info.name);
  try {
    auv::mpc::check_ga_budget(setup.mission);
  } catch (const auv::ConfigError& e) {
    std::cerr << info.name << ": configuration error: " << e.what() << std::endl;
    return auv::kExitConfigError;
  }
  if (cli.flag("check")) return auv::kExitOk;  // the launcher's check, before any process is on DDS
  auv::install_stop_handlers();
  const auv::MissionConfig& mission = setup.mission;
  try {
    auv::LoopNode node(setup, info.name);
    // Only this vehicle's processes count: a state from its plant or bridge, a reference from its guidance.
    auv::AdmittedReader<auv::msg::VehicleState> states(node, auv::AnnouncedWriters::vehicle_sides(), "a state");
    auv::AdmittedReader<auv::msg::HeadingReference> refs(node, {"auv_guidance"}, "a heading reference");
    auv::dds::Writer<auv::msg::RudderCommand> rudder_writer(node.participant());
    if (!auv::wait_for_readers(
            rudder_writer, setup.with_recorder ? 2 : 1, setup.startup_timeout,
            setup.with_recorder ? std::vector<std::string>{"auv_recorder"} : std::vector<std::string>{}))
      node.health().warn(0, "startup",
                         "not every reader of auv/rudder is there after the start-up timeout: " +
                             auv::matched_text(rudder_writer.matched_participants(), {"auv_plant", "auv_recorder"}));
    // One auv_mpc per vehicle: a second one (another launch of the same vehicle) must not answer.
    if (auv::refuse_second_instance(node.participant(), info.name, mission.vehicle_id)) return auv::kExitRefused;
    auv::mpc::MpcAnswering mpc(mission, states.reader().deadline_s(), auv::monotonic_s());
    const auto counters = [&] {
      auv::Counters c = mpc.counters();
      c.insert(c.end(), {{"samples_not_from_vehicle_side", states.rejected()},
                         {"refs_not_from_guidance", refs.rejected()},
                         {"samples_overflowed", states.reader().overflowed() + refs.reader().overflowed()}});
      return c;
    };
    // One step: take what arrived, answer what can be answered; the main loop steps when the
    // failsafe watchdog is due (see ListenerStepper).
    auv::ListenerStepper stepper({&states.reader(), &refs.reader()}, [&] {
      auv::Notes notes;
      while (auto s = states.take()) mpc.take_state(s->msg, auv::monotonic_s(), notes);
      while (auto r = refs.take()) mpc.take_ref(r->msg, notes);
      const auv::mpc::MpcStep step = mpc.answer(auv::monotonic_s());
      if (step.command) rudder_writer.write(*step.command);
      node.report(notes, step.notes, step.seq, counters(), step.due);
    });
    stepper.run_until_stopped(
        node.signal(), [&] { return mpc.next_event_s(); }, 1000ms);
    node.finish(mpc.tick(), counters(), "auv/rudder", rudder_writer);
    std::cerr << "auv_mpc: " << mpc.summary() << std::endl;
    return auv::kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "auv_mpc: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

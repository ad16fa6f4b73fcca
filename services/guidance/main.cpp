// auv_guidance: the guidance law as a DDS process. Event-driven: when a tick's state (and, for the
// pursuit laws, its target contact) is in, it publishes that tick's heading reference; the
// answering rules are GuidanceAnswering's (guidance_logic.hpp), shared with auv_sim.
#include <chrono>
#include <iostream>

#include "auv/common/loop_node.hpp"
#include "guidance_info.hpp"
#include "guidance_logic.hpp"

int main(int argc, char** argv) {
  using namespace std::chrono_literals;
  const auv::ProgramInfo info = auv::guidance_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  const auv::NodeSetup setup = auv::setup_node(cli, info.name);
  const auv::MissionConfig& mission = setup.mission;
  auv::install_stop_handlers();
  try {
    auv::LoopNode node(setup, info.name);
    // Only this vehicle's plant or bridge says where it is and what its sonar sees.
    auv::AdmittedReader<auv::msg::VehicleState> states(node, auv::AnnouncedWriters::vehicle_sides(), "a state");
    auv::AdmittedReader<auv::msg::TargetContact> contacts(node, auv::AnnouncedWriters::vehicle_sides(),
                                                          "a target contact");
    auv::dds::Writer<auv::msg::HeadingReference> ref_writer(node.participant());
    if (!auv::wait_for_readers(ref_writer, setup.with_recorder ? 2 : 1, setup.startup_timeout,
                               setup.with_recorder ? std::vector<std::string>{"auv_mpc", "auv_recorder"}
                                                   : std::vector<std::string>{"auv_mpc"}))
      node.health().warn(0, "startup",
                         "not every reader of auv/heading_ref is there after the start-up timeout: " +
                             auv::matched_text(ref_writer.matched_participants(), {"auv_mpc", "auv_recorder"}));
    // One auv_guidance per vehicle: a second one (another launch of the same vehicle) must not answer.
    if (auv::refuse_second_instance(node.participant(), info.name, mission.vehicle_id)) return auv::kExitRefused;
    auv::guidance::GuidanceAnswering guidance(mission, states.reader().deadline_s(), auv::monotonic_s());
    const auto counters = [&] {
      auv::Counters c = guidance.counters();
      c.push_back({"samples_not_from_vehicle_side", states.rejected() + contacts.rejected()});
      return c;
    };
    int exit_code = auv::kExitOk;
    // One step: take what arrived, answer the tick if its inputs are in (see ListenerStepper).
    auv::ListenerStepper stepper({&states.reader(), &contacts.reader()}, [&] {
      if (exit_code != auv::kExitOk) return;  // the stop takes a moment to land; meanwhile nothing more flies
      auv::Notes notes;
      while (auto s = states.take()) guidance.take_state(s->msg, auv::monotonic_s(), notes);
      while (auto c = contacts.take()) guidance.take_contact(c->msg, notes);
      const auv::guidance::GuidanceStep step = guidance.answer(auv::monotonic_s());
      if (step.ref) ref_writer.write(*step.ref);
      node.report(notes, step.notes, step.seq, counters(), step.due);
      if (step.abort) {  // the mission ends here, as auv_sim ends it
        exit_code = auv::kExitAborted;
        auv::request_stop();
      }
    });
    stepper.run_until_stopped(
        node.signal(), [&] { return guidance.next_event_s(); }, 1000ms);
    node.finish(guidance.tick(), counters(), "auv/heading_ref", ref_writer);
    std::cerr << "auv_guidance: " << guidance.summary() << std::endl;
    return exit_code;
  } catch (const std::exception& e) {
    std::cerr << "auv_guidance: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

// auv_bridge: auv_plant's DDS interface with a real vehicle behind it. The vehicle's navigation and
// sonar-contact sentences become auv/state and auv/target; auv/rudder goes back as a rudder-demand
// sentence with the tick's seq. The failsafes are the plant's, plus one for a silent link.
#include <chrono>
#include <iostream>
#include <optional>

#include "auv/common/config_reader.hpp"
#include "auv/common/loop_node.hpp"
#include "bridge_info.hpp"
#include "bridge_logic.hpp"
#include "link_config.hpp"
#include "link_pump.hpp"
#include "link_transport.hpp"

int main(int argc, char** argv) {
  using namespace std::chrono_literals;
  const auv::ProgramInfo info = auv::bridge_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  auv::NodeSetup setup = auv::setup_node(cli, info.name);
  auv::apply_clock_option(cli, setup.mission);
  auv::link::LinkConfig link = auv::link::load_link_or_exit(cli, auv::link::LinkSide::kBridge, info.name);
  const std::optional<auv::link::LinkKey> key = auv::link::load_key_or_exit(cli, link, info.name);
  const auv::MissionConfig& mission = setup.mission;
  auv::install_stop_handlers();
  auv::ThrottledLog drops(info.name);
  try {
    std::unique_ptr<auv::link::Transport> transport = auv::link::open_transport(link, auv::link::LinkSide::kBridge);
    auv::LoopNode node(setup, info.name);
    // One source of truth per vehicle. Joining a flight in progress is fine for a bridge (the vehicle
    // holds the state and its sentences say the tick); a second vehicle side is not.
    auv::VehicleSideGuard guard(node.participant(), mission.vehicle_id);
    auv::dds::Writer<auv::msg::VehicleState> state_writer(node.participant());
    auv::dds::Writer<auv::msg::TargetContact> target_writer(node.participant());
    // As auv_plant: only this vehicle's auv_mpc commands the rudder, and the flight ends at the tick
    // its auv_guidance marks the mission complete (the last waypoint), not at the file's tick cap.
    auv::AdmittedReader<auv::msg::RudderCommand> rudder(node, {"auv_mpc"}, "a rudder command");
    auv::AdmittedReader<auv::msg::HeadingReference> refs(node, {"auv_guidance"},
                                                         "a heading reference saying the mission is complete");
    auv::bridge::BridgeParams params =
        auv::bridge::bridge_params(mission, rudder.reader().deadline_s(), link.silence_timeout_s, link.demand_lead_s);
    params.seq_window_ahead = link.seq_window_ahead;
    params.plausibility = link.plausibility;
    params.startup_timeout_s = 1e-3 * static_cast<double>(setup.startup_timeout.count());
    auv::bridge::BridgeLogic bridge(params);
    const auv::VehicleSideLinks loop(state_writer, target_writer, rudder.reader(), setup.with_recorder);
    const auto links = [&] { return loop.text(); };

    // Start gate, as auv_plant's: every reader of our topics matched before tick 0 goes out, or at
    // least the loop's own.
    std::string gate_warning;
    const std::string gate = loop.start_gate(state_writer, target_writer, setup.startup_timeout, &gate_warning);
    if (auv::stop_requested()) return auv::kExitOk;
    if (guard.refuse(info.name, setup.expected_peers)) return auv::kExitRefused;
    if (!gate.empty()) return node.abort(auv::abort_note(0, "startup", gate));
    if (!gate_warning.empty()) node.health().warn(0, "startup", gate_warning);
    std::cerr << "auv_bridge: " << mission.name << " (" << mission.ticks << " ticks, " << auv::to_string(mission.clock)
              << " clock, domain " << setup.dds.domain_id << ") over " << transport->describe() << ", "
              << (key ? "sentences authenticated (HMAC-SHA256, key " + link.key_file + ")" : "no authentication")
              << "; waiting for the vehicle" << std::endl;

    // With a key: the hello answers are tagged under the link's key, the demands under the session's
    // (the pump's handshake settles it before the first tick sentence is handed over). This thread only.
    std::optional<auv::link::Authenticator> signer, session_signer;
    if (key) signer.emplace(*key);
    const auv::link::LinkPump* pump_for_session = nullptr;  // set once the pump exists
    const auto demand_signer = [&]() -> auv::link::Authenticator* {
      if (!key) return nullptr;
      if (!session_signer && pump_for_session)
        if (const auto k = pump_for_session->session_key()) session_signer.emplace(*k);
      return session_signer ? &*session_signer : nullptr;
    };
    auv::LockstepAckWindow ack_window(mission.clock == auv::ClockMode::kLockstep);
    std::uint64_t send_failures = 0;
    const auto act = [&](const auv::bridge::Actions& a) {
      if (a.state) {
        ack_window.before_tick(state_writer, a.state->seq());
        state_writer.write(*a.state);
      }
      if (a.contact) target_writer.write(*a.contact);
      std::string err;
      if (a.hello_answer && !transport->send(auv::link::encode(*a.hello_answer, &*signer), err)) {
        ++send_failures;
        node.health().warn(bridge.tick(), "send", "hello answer not sent: " + err);
      }
      if (a.demand) {
        auv::link::Authenticator* const demand_auth = demand_signer();
        if (key && !demand_auth) err = "no session key yet (the handshake has not settled)";
        if ((key && !demand_auth) || !transport->send(auv::link::encode(*a.demand, demand_auth), err)) {
          ++send_failures;
          node.health().warn(bridge.tick(), "send",
                             "rudder demand of tick " + std::to_string(a.demand->seq) + " not sent: " + err);
        }
      }
      for (const auv::Note& n : bridge.notes(a))
        if (auv::bridge::BridgeLogic::log_only(n)) drops.warn(n.code, bridge.count_of(n), [&n] { return n.text; });
        else node.health().say(n);
    };
    // Every counter of the logic and of the pump, one class per name.
    const auto counters = [&](const auv::link::LinkPump& pump) {
      auv::Counters c = bridge.counters();
      const auv::Counters p = pump.counters();
      c.insert(c.end(), {{"send_failures", send_failures}, {"commands_not_from_mpc", rudder.rejected()}});
      c.insert(c.end(), p.begin(), p.end());
      return c;
    };
    const auto summary = [&](const auv::link::LinkPump& pump) {
      std::cerr << bridge.summary(info.name, send_failures, pump.dropped().total(), pump.dropped().summary())
                << pump.summary() << std::flush;
    };
    auv::link::LinkPump pump(
        *transport, link.max_line_length, key ? &*key : nullptr, [&node] { node.signal().notify(); }, info.name);
    pump_for_session = &pump;
    bool summarised = false, session_said = false;
    while (!auv::stop_requested()) {
      node.signal().wait_until(auv::wake_at(bridge.next_event_s(), 100ms));
      const auto take_completion = [&] {
        while (auto r = refs.take())
          if (r->msg.vehicle_id() == mission.vehicle_id && r->msg.mission_complete()) bridge.complete_at(r->msg.seq());
      };
      take_completion();  // first: the vehicle's next tick must not start past the complete one
      for (const auv::link::Input& in : pump.take()) {
        if (in.hello) {
          act(bridge.on_hello(*in.hello, in.time_s));
          continue;
        }
        if (key && !session_said && auv::link::is_tick_sentence(in.sentence)) {
          if (const auto nv = pump.session_vehicle_nonce()) {
            bridge.session_started(*nv, *pump.bridge_nonce());
            std::cerr << "auv_bridge: handshake: session of vehicle nonce " << auv::link::nonce_prefix(*nv)
                      << " and bridge nonce " << auv::link::nonce_prefix(*pump.bridge_nonce())
                      << " settled: tick sentences are tagged under its key" << std::endl;
            session_said = true;
          }
        }
        act(bridge.on_sentence(in.sentence, in.time_s));
      }
      if (key) act(bridge.on_refused_tags(pump.dropped()[auv::link::ParseError::kBadTag], auv::monotonic_s()));
      if (const std::string e = pump.take_error(); !e.empty()) node.health().warn(bridge.tick(), "link", e);
      const auto commanding = bridge.commanding_writer();
      if (const auto gone = bridge.check_commanding_writer(!commanding || rudder.reader().writer_live(*commanding)))
        node.health().say(*gone);
      while (auto m = rudder.take()) {
        const std::uint64_t writer = auv::dds::writer_id(m->writer);
        const auv::bridge::Actions a = bridge.on_rudder(m->msg, writer);
        if (a.second_writer)
          node.health().say(auv::plant::second_writer_note(
              bridge.tick(), m->msg, mission.vehicle_id, rudder.reader().writer_participant(writer),
              rudder.reader().writer_participant(*bridge.commanding_writer())));
        act(a);
      }
      take_completion();  // and after the rudder: the complete tick's answer ends the flight at once
      const double t = auv::monotonic_s();
      act(bridge.on_time(t));
      node.health().publish_counters(bridge.tick(), counters(pump));
      for (const auv::Note& n : bridge.liveness(t, transport->describe(), links)) {
        if (!n.abort()) {
          node.health().say(n);
          continue;
        }
        summary(pump);
        return node.abort(n);
      }
      if (bridge.done() && !summarised) {
        node.health().publish_counters(bridge.tick(), counters(pump), auv::Health::Counting::kFinal);
        std::cerr << "auv_bridge: " << bridge.done_text() << std::endl;
        summarised = true;
      }
    }
    node.finish(bridge.tick(), counters(pump), "auv/state or auv/target", state_writer, target_writer);
    summary(pump);
    return auv::kExitOk;
  } catch (const auv::link::LinkError& e) {
    std::cerr << "auv_bridge: link: " << e.what() << std::endl;
    return auv::kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "auv_bridge: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

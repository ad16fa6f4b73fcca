// auv_bridge: auv_plant's DDS interface with a real vehicle behind it. The vehicle's navigation and
// sonar-contact sentences become auv/state and auv/target; auv/rudder goes back as a rudder-demand
// sentence with the tick's seq. The failsafes are the plant's, plus one for a silent link.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>

#include "auv/common/config_reader.hpp"
#include "auv/common/health.hpp"
#include "auv/common/node.hpp"
#include "auv/common/vehicle_side.hpp"
#include "auv/common/runtime.hpp"
#include "bridge_logic.hpp"
#include "link_config.hpp"
#include "link_pump.hpp"
#include "link_transport.hpp"
#include "bridge_info.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

double now_s() { return 1e-9 * static_cast<double>(auv::monotonic_ns()); }

constexpr int kExitAborted = 4;
constexpr int kExitRefused = 5;

// For what a flood can cause thousands of times a second (dropped sentences): at most one line per
// key every 2 s, like RateLimitedLog, and the text is made only when the line is printed.
class ThrottledLog {
 public:
  explicit ThrottledLog(std::string program) : program_(std::move(program)) {}
  template <typename MakeText>
  void warn(const std::string& key, std::uint64_t so_far, MakeText make_text) {
    const auto now = Clock::now();
    auto it = last_.find(key);
    if (it != last_.end() && now - it->second < 2s) return;
    last_[key] = now;
    std::cerr << (program_ + ": " + make_text() + " (" + std::to_string(so_far) + " so far)\n") << std::flush;
  }

 private:
  std::string program_;
  std::map<std::string, Clock::time_point> last_;
};

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = auv::bridge_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  auv::NodeSetup setup = auv::setup_node(cli, info.name);
  auv::apply_clock_option(cli, setup.mission);
  auv::link::LinkConfig link;
  try {
    link = auv::link::load_link_config(auv::link::resolve_link_path(cli.value_or("link", "udp")));
  } catch (const auv::ConfigError& e) {
    std::cerr << info.name << ": configuration error: " << e.what() << "\n";
    return auv::kExitConfigError;
  }
  if (auto d = cli.value("device")) {
    if (link.transport != auv::link::TransportKind::kSerial) cli.usage_error("--device needs a serial link file");
    link.bridge_device = *d;
  }
  const std::optional<auv::link::LinkKey> key = auv::link::load_key_or_exit(cli, link, info.name);
  const auv::MissionConfig& mission = setup.mission;
  auv::install_stop_handlers();
  ThrottledLog drops(info.name);
  try {
    std::unique_ptr<auv::link::Transport> transport = auv::link::open_transport(link, auv::link::LinkSide::kBridge);
    auv::dds::Participant participant(setup.dds, "auv_bridge");
    auv::Health health(participant, info.name, mission.vehicle_id, mission.sample_period_s);
    auto abort_mission = [&](std::uint64_t seq, const std::string& code, const std::string& why) {
      health.abort(seq, code, why);
      health.flush(2s);  // the recorder must hear why before this process is gone
      return kExitAborted;
    };
    // One source of truth per vehicle. Joining a flight in progress is fine for a bridge (the vehicle
    // holds the state and its sentences say the tick); a second vehicle side is not.
    auv::VehicleSideGuard guard(participant, mission.vehicle_id);
    auv::dds::Signal signal;
    auv::dds::Writer<auv::msg::VehicleState> state_writer(participant);
    auv::dds::Writer<auv::msg::TargetContact> target_writer(participant);
    auv::dds::Reader<auv::msg::RudderCommand> rudder_reader(participant, signal);
    auv::bridge::BridgeParams params =
        auv::bridge::bridge_params(mission, rudder_reader.deadline_s(), link.silence_timeout_s, link.demand_lead_s);
    params.seq_window_ahead = link.seq_window_ahead;
    params.plausibility = link.plausibility;
    auv::bridge::BridgeLogic bridge(params);

    const auv::VehicleSideLinks loop(state_writer, target_writer, rudder_reader, setup.with_recorder);
    auto links = [&] { return loop.text(); };

    // Start gate, as auv_plant's: every reader of our topics matched before tick 0 goes out, or at
    // least the loop's own.
    std::string gate_warning;
    const std::string gate = loop.start_gate(state_writer, target_writer, setup.startup_timeout, &gate_warning);
    if (auv::stop_requested()) return auv::kExitOk;
    if (guard.refuse(info.name)) return kExitRefused;
    if (!gate.empty()) return abort_mission(0, "startup", gate);
    if (!gate_warning.empty()) health.warn(0, "startup", gate_warning);
    std::cerr << "auv_bridge: " << mission.name << " (" << mission.ticks << " ticks, "
              << auv::to_string(mission.clock) << " clock, domain " << setup.dds.domain_id << ") over "
              << transport->describe() << ", "
              << (key ? "sentences authenticated (HMAC-SHA256, key " + link.key_file + ")" : "no authentication")
              << "; waiting for the vehicle" << std::endl;

    std::optional<auv::link::Authenticator> signer;  // tags the demands (this thread only)
    if (key) signer.emplace(*key);
    auv::LockstepAckWindow ack_window(mission.clock == auv::ClockMode::kLockstep);
    std::uint64_t send_failures = 0;
    char silence[32];
    std::snprintf(silence, sizeof silence, "%g", link.silence_timeout_s);
    auto act = [&](const auv::bridge::Actions& a) {
      if (a.state) {
        ack_window.before_tick(state_writer, a.state->seq());
        state_writer.write(*a.state);
      }
      if (a.contact) target_writer.write(*a.contact);
      if (a.demand) {
        std::string err;
        if (!transport->send(auv::link::encode(*a.demand, signer ? &*signer : nullptr), err)) {
          ++send_failures;
          health.warn(bridge.tick(), "send", "rudder demand of tick " + std::to_string(a.demand->seq) + " not sent: " + err);
        }
      }
      if (!(a.rudder_missed || a.rejected_command || a.past_seq || a.future_seq || a.repeated_seq || a.implausible ||
            a.unexpected_sentence || a.link_lost || a.link_restored))
        return;
      const std::string tick = std::to_string(bridge.tick());
      const auto seq = [&a] { return std::to_string(a.dropped_seq); };
      if (a.rudder_missed)
        health.warn(bridge.tick(), "missed", "no rudder command for tick " + tick + " in time: the failsafe decision goes to the vehicle");
      if (a.rejected_command) health.warn(bridge.tick(), "invalid_command", "rejected a rudder command (NaN, inf or beyond 90 deg)");
      if (a.past_seq)
        drops.warn("past_seq", bridge.past_seq_sentences(), [&] {
          return "dropped a sentence of seq " + seq() + ", before the tick in hand " + tick + " (past_seq)";
        });
      if (a.future_seq)
        drops.warn("future_seq", bridge.future_seq_sentences(), [&] {
          return "dropped a sentence of seq " + seq() + ", beyond the window ahead of tick " + tick +
                 " or the mission's end (future_seq)";
        });
      if (a.repeated_seq)
        drops.warn("repeated_seq", bridge.repeated_seq_sentences(),
                   [&] { return "dropped a repeated $PAUVS of tick " + seq() + " (repeated_seq)"; });
      if (a.implausible)
        drops.warn("implausible", bridge.implausible_states(), [&] {
          return "a $PAUVN the vehicle cannot have reached from tick " + tick + " (" +
                 auv::link::to_string(a.implausible->rule) + ": " + a.implausible->detail +
                 "): published flagged STATUS_IMPLAUSIBLE, not taken";
        });
      if (a.unexpected_sentence)
        drops.warn("unexpected", bridge.unexpected_sentences(),
                   [] { return std::string("dropped a $PAUVR from the vehicle's side (an echo on the line?)"); });
      if (a.link_lost)
        health.warn(bridge.tick(), "link_lost", "no valid sentence from the vehicle for " + std::string(silence) + " s at tick " + tick +
                                  ": auv/state flagged failsafe + link lost, rudder neutral");
      if (a.link_restored) health.warn(bridge.tick(), "link_restored", "the vehicle speaks again at tick " + tick);
    };

    // Only this vehicle's auv_mpc commands the rudder (as in auv_plant).
    auv::AnnouncedWriters mpc(participant, {"auv_mpc"}, mission.vehicle_id);
    // As auv_plant: the flight ends at the tick this vehicle's auv_guidance marks the mission
    // complete (the last waypoint accepted), not at the mission file's tick cap.
    auv::dds::Reader<auv::msg::HeadingReference> ref_reader(participant, signal);
    auv::AnnouncedWriters guidance(participant, {"auv_guidance"}, mission.vehicle_id);
    auto take_completion = [&] {
      while (auto sample = ref_reader.take_sample()) {
        const auv::msg::HeadingReference& r = sample->msg;
        if (r.vehicle_id() != mission.vehicle_id || !r.mission_complete()) continue;
        if (guidance.admits(sample->writer, health, r.seq(), "a heading reference saying the mission is complete"))
          bridge.complete_at(r.seq());
      }
    };
    // Every counter of the logic and of the pump, one class per name: on auv/counters (metrics.json
    // processes.auv_bridge) and in the exit summary.
    auto counters = [&](const auv::link::LinkPump& pump) {
      auv::Health::Counters c{{"ticks_answered", bridge.ticks_answered()},
                              {"failsafe_ticks", bridge.failsafe_ticks()},
                              {"missed_commands", bridge.missed_ticks()},
                              {"rejected_invalid_commands", bridge.rejected_commands()},
                              {"link_lost", bridge.link_lost_events()},
                              {"send_failures", send_failures},
                              {"unexpected_sentences", bridge.unexpected_sentences()},
                              {"past_seq", bridge.past_seq_sentences()},
                              {"future_seq", bridge.future_seq_sentences()},
                              {"repeated_seq", bridge.repeated_seq_sentences()},
                              {"implausible", bridge.implausible_states()},
                              {"repeated_navigation", bridge.repeated_navigation()},
                              {"demand_resends", bridge.demand_resends()},
                              {"second_writer_commands", bridge.second_writer_commands()},
                              {"commands_not_from_mpc", mpc.rejected()},
                              {"link_datagrams", pump.datagrams()},
                              {"link_sentences", pump.sentences()},
                              {"link_duplicates", pump.duplicates()},
                              {"link_overflowed", pump.overflowed()},
                              {"dropped_lines", pump.dropped().total()}};
      const auv::link::ErrorCounts dropped = pump.dropped();
      for (std::size_t i = 0; i < auv::link::kParseErrorCount; ++i)
        c.emplace_back(std::string("dropped_") + auv::link::to_string(static_cast<auv::link::ParseError>(i)),
                       dropped.by_class[i]);
      return c;
    };
    // The exit summary: every counter of the logic and of the pump, one class per name.
    auto summary = [&](const auv::link::LinkPump& pump) {
      const auv::link::ErrorCounts dropped = pump.dropped();
      std::cerr << "auv_bridge: " << bridge.ticks_answered() << " ticks answered, " << bridge.failsafe_ticks()
                << " failsafe ticks, " << bridge.missed_ticks() << " missed rudder deadlines, "
                << bridge.rejected_commands() << " rejected commands, link lost " << bridge.link_lost_events()
                << " times, " << send_failures << " send failures\n"
                << "auv_bridge: dropped lines: " << dropped.total() << " (" << dropped.summary() << "), "
                << bridge.unexpected_sentences() << " unexpected sentences\n"
                << "auv_bridge: sequence: past_seq " << bridge.past_seq_sentences() << ", future_seq "
                << bridge.future_seq_sentences() << ", repeated_seq " << bridge.repeated_seq_sentences()
                << " (dropped); implausible " << bridge.implausible_states() << " (flagged, not taken); "
                << bridge.repeated_navigation() << " repeated navigation sentences, " << bridge.demand_resends()
                << " demands re-sent\n"
                << "auv_bridge: link input: " << pump.datagrams() << " datagrams, " << pump.bytes() << " bytes, "
                << pump.sentences() << " sentences, " << pump.duplicates() << " duplicates, " << pump.overflowed()
                << " overflowed, " << pump.tags_unchecked() << " tags unchecked, " << pump.log_lines_suppressed()
                << " drop log lines suppressed" << std::endl;
    };
    {
      auv::link::LinkPump pump(*transport, link.max_line_length, key ? &*key : nullptr, [&signal] { signal.notify(); },
                               info.name);
      bool summarised = false;
      const double started_s = now_s();
      double report_at_s = 0;
      while (!auv::stop_requested()) {
        const double next = bridge.next_event_s();
        auto wake = Clock::now() + 100ms;
        if (std::isfinite(next)) {
          const auto in = std::chrono::duration<double>(std::max(0.0, next - now_s()));
          wake = std::min(wake, Clock::now() + std::chrono::duration_cast<Clock::duration>(in));
        }
        signal.wait_until(wake);
        take_completion();  // first: the vehicle's next tick must not start past the complete one
        for (const auv::link::Input& in : pump.take()) act(bridge.on_sentence(in.sentence, in.time_s));
        if (const std::string e = pump.take_error(); !e.empty()) health.warn(bridge.tick(), "link", e);
        if (const auto w = bridge.commanding_writer(); w && !rudder_reader.writer_live(*w)) {
          bridge.release_writer();
          health.warn(bridge.tick(), "commanding_writer_gone", "the writer of auv/rudder commanding vehicle " +
                                                                   std::to_string(mission.vehicle_id) +
                                                                   " is gone; the next to answer takes over");
        }
        while (auto m = rudder_reader.take_sample()) {
          if (!mpc.admits(m->writer, health, m->msg.seq(), "a rudder command")) continue;
          const std::uint64_t writer = auv::dds::writer_id(m->writer);
          const auv::bridge::Actions a = bridge.on_rudder(m->msg, writer);
          if (a.second_writer)
            health.warn(bridge.tick(), "second_writer",
                        "did not apply a command for tick " + std::to_string(m->msg.seq()) + " from a second writer of "
                        "auv/rudder (" + rudder_reader.writer_participant(writer) + "): vehicle " +
                            std::to_string(mission.vehicle_id) + " is commanded by " +
                            rudder_reader.writer_participant(*bridge.commanding_writer()));
          act(a);
        }
        take_completion();  // and after the rudder: the complete tick's answer ends the flight at once
        const double t = now_s();
        act(bridge.on_time(t));
        health.publish_counters(bridge.tick(), counters(pump));
        // Liveness, as auv_plant's: the vehicle must speak within the start-up timeout, and a
        // lockstep tick may wait for its command at most the stall timeout (said each second).
        if (!bridge.heard_vehicle() && t - started_s > std::chrono::duration<double>(setup.startup_timeout).count()) {
          summary(pump);
          return abort_mission(0, "startup", "start-up: no valid sentence from the vehicle within " +
                                                 std::to_string(setup.startup_timeout.count() / 1000) + " s over " +
                                                 transport->describe());
        }
        if (const auto since = bridge.waiting_since_s(); since && mission.clock == auv::ClockMode::kLockstep) {
          const double waited = t - *since;
          if (waited > mission.stall_timeout_s) {
            summary(pump);
            return abort_mission(bridge.tick(), "stall", "stall: no auv/rudder for tick " + std::to_string(bridge.tick()) +
                                                              " within mission.stall_timeout_s = " +
                                                              std::to_string(static_cast<int>(mission.stall_timeout_s)) +
                                                              " s (lockstep): " + links());
          }
          if (waited >= 1.0 && t >= report_at_s) {
            health.warn(bridge.tick(), "waiting", "tick " + std::to_string(bridge.tick()) + ": no auv/rudder for it for " +
                                                      std::to_string(static_cast<int>(waited)) + " s (lockstep waits); " + links());
            report_at_s = t + 1.0;
          }
        }
        if (bridge.done() && !summarised) {
          health.publish_counters(bridge.tick(), counters(pump), auv::Health::Counting::kFinal);  // the final ones
          if (const auto at = bridge.completed_at(); at && *at + 1 < mission.ticks)
            std::cerr << "auv_bridge: mission complete at tick " << *at << " (guidance), ";
          else
            std::cerr << "auv_bridge: mission done, ";
          std::cerr << bridge.ticks_answered() << " ticks answered" << std::endl;
          summarised = true;
        }
      }
      health.publish_counters(bridge.tick(), counters(pump), auv::Health::Counting::kFinal);
      if (!auv::dds::flush_writers(2s, state_writer, target_writer))  // as auv_plant's end
        std::cerr << "auv_bridge: a reader of auv/state or auv/target had not acknowledged the flight's end within 2 s"
                  << std::endl;
      health.flush(1s);
      summary(pump);
    }
    return auv::kExitOk;
  } catch (const auv::link::LinkError& e) {
    std::cerr << "auv_bridge: link: " << e.what() << std::endl;
    return auv::kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "auv_bridge: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

// auv_vehicle_emulator: plays the vehicle at the far end of auv_bridge's link, with the plant core
// of auv_plant, so a hardware-in-the-loop run can be flown and compared on one machine. It speaks
// only the link protocol (docs/vehicle-protocol.md); it joins no DDS domain.
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>
#include <thread>

#include "auv/common/cli.hpp"
#include "auv/common/config_reader.hpp"
#include "auv/common/failsafe.hpp"
#include "auv/common/mission_config.hpp"
#include "auv/common/node.hpp"
#include "auv/common/runtime.hpp"
#include "bridge_logic.hpp"
#include "fault_injector.hpp"
#include "line_assembler.hpp"
#include "link_config.hpp"
#include "link_handshake.hpp"
#include "link_pump.hpp"
#include "link_transport.hpp"
#include "plant_logic.hpp"
#include "vehicle_emulator_info.hpp"
#include "vehicle_ticks.hpp"

using namespace std::chrono_literals;

int main(int argc, char** argv) {
  const auv::ProgramInfo info = auv::vehicle_emulator_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  auv::MissionConfig mission = auv::load_mission_or_exit(cli, info.name);
  auv::apply_clock_option(cli, mission);
  auv::link::LinkConfig link = auv::link::load_link_or_exit(cli, auv::link::LinkSide::kVehicle, info.name);
  const std::optional<auv::link::LinkKey> key = auv::link::load_key_or_exit(cli, link, info.name);
  std::vector<auv::emulator::Attack> attacks;
  std::optional<auv::emulator::FloodSpec> flood;
  std::optional<auv::emulator::RecordedLines> replay;
  try {
    if (auto a = cli.value("attack")) attacks = auv::emulator::parse_attacks(*a);
    if (auto f = cli.value("flood")) flood = auv::emulator::parse_flood(*f);
    if (auto r = cli.value("replay-lines")) {
      std::ifstream in(*r);
      if (!in) throw std::invalid_argument("--replay-lines: cannot read " + *r);
      replay = auv::emulator::parse_recording(std::string(std::istreambuf_iterator<char>(in), {}));
    }
  } catch (const std::invalid_argument& e) {
    cli.usage_error(e.what());
  }
  if (flood && link.transport != auv::link::TransportKind::kUdp) cli.usage_error("--flood needs a UDP link");
  auv::install_stop_handlers();
  auv::RateLimitedLog log(info.name);
  try {
    std::unique_ptr<auv::link::Transport> transport = auv::link::open_transport(link, auv::link::LinkSide::kVehicle);
    // The vehicle's watchdog holds a demand over the loop's deadline (failsafe.hpp), as auv_plant.
    auv::plant::PlantLogic plant(mission, auv::failsafe::deadline_s(mission.sample_period_s));
    // With a key, the handshake first (docs/vehicle-protocol.md, "Authentication"): hello with this
    // run's nonce until the bridge answers; the tick sentences are then tagged under the session key,
    // and only demands tagged under it are taken.
    std::optional<auv::link::VehicleHandshake> handshake;
    if (key) handshake.emplace(*key, auv::link::random_nonce());
    const auto make_reader = [&] {
      return handshake ? auv::link::SentenceReader(link.max_line_length, *handshake)
                       : auv::link::SentenceReader(link.max_line_length);
    };
    auv::link::SentenceReader reader = make_reader();
    auv::link::Authenticator* auth = nullptr;  // the tick sentences' tags: the session's (none without a key)
    auv::link::ErrorCounts dropped;
    std::uint64_t demands = 0, failsafe_demands = 0, stale = 0, unexpected = 0, watchdog_ticks = 0, send_failures = 0,
                  foreign_answers = 0;
    const bool realtime = mission.clock == auv::ClockMode::kRealtime;
    auv::emulator::FaultInjector faults(attacks, flood, *transport, auth, info.name,
                                        cli.value("record-lines").value_or(""), replay);
    std::cerr << info.name << ": playing " << mission.name << " (" << mission.ticks << " ticks, "
              << auv::to_string(mission.clock) << " clock) over " << transport->describe() << ", "
              << (key ? "sentences authenticated (HMAC-SHA256, key " + link.key_file + ")" : "no authentication")
              << std::endl;

    auto send = [&](const std::string& lines) {
      std::string err;
      if (!transport->send(lines, err)) {
        ++send_failures;
        log.warn("send", "sentences of tick " + std::to_string(plant.seq()) + " not sent: " + err);
      }
    };

    // The tick protocol is auv_plant's (VehicleTicks): tick 0 unpaced until the bridge answers it
    // (the handshake, whose answer flies), then realtime paced from there, lockstep as fast as the
    // demands come; unanswered sentences re-sent every 250 ms. No stall or start-up limit: the
    // bridge decides those. A tick without a demand in time flies on the vehicle's own watchdog.
    auv::plant::VehicleTicks ticks(auv::plant::vehicle_tick_rules(mission));
    std::string lines;     // the tick in hand's sentences, as sent
    std::string injected;  // --replay-lines: lines of another run's bridge, taken before the link's
    auv::link::SentenceReader injected_reader = make_reader();
    std::optional<auv::msg::RudderCommand> cmd;
    const std::string hello = handshake ? auv::link::encode(handshake->hello(), &handshake->link_auth()) : "";
    const auto act = [&](const auv::plant::TickActions& a) {
      if (a.fly_missing) {
        ++watchdog_ticks;
        log.warn("missed", "no rudder demand for tick " + std::to_string(plant.seq()) +
                               " in time: the vehicle's watchdog decides");
      }
      if (a.fly || a.fly_missing) plant.advance(a.fly ? &*cmd : nullptr);
      cmd.reset();
      // Until the first demand the hello goes with each repeat of tick 0: should the bridge have let
      // this run's hello go for replayed ones of other runs, it takes it again.
      if (a.resend && handshake && demands == 0) send(hello);
      if (a.resend) send(lines);
      if (!a.publish || a.resend) return;
      const std::uint64_t k = plant.seq();
      const std::string phase = std::to_string(k);
      if (const std::string r = faults.replay_sent(phase); !r.empty()) send(r);
      injected += faults.replay_received(phase);
      const auv::link::NavSentence nav = auv::bridge::to_nav(plant.state());
      lines = auv::link::encode(faults.navigation(k, nav), auth) +
              auv::link::encode(auv::bridge::to_sentence(plant.contact()), auth);
      send(lines);
      faults.record(phase, true, lines);
      if (k == 0)  // a recorded hello of another run again, once this run's session is settled
        if (const std::string r = faults.replay_hello_again(); !r.empty()) send(r);
      faults.after_tick(k, nav, lines, send);
    };
    // A line from the bridge (or, with --replay-lines, one another run's bridge sent).
    const auto take = [&](const auv::link::Received& in) {
      const auto* d = in.sentence ? std::get_if<auv::link::DemandSentence>(&*in.sentence) : nullptr;
      if (!in.sentence) {
        dropped.add(in.error);
        log.warn(auv::link::to_string(in.error),
                 std::string("dropped a line from the bridge (") + auv::link::to_string(in.error) + "): " + in.detail);
        return;
      }
      faults.record(handshake && !handshake->established() ? auv::emulator::kHelloPhase : std::to_string(plant.seq()),
                    false, in.line);
      if (const auto* answer = std::get_if<auv::link::HelloAnswerSentence>(&*in.sentence); answer && handshake) {
        const auv::link::AnswerKind kind = handshake->on_answer(*answer);
        if (kind == auv::link::AnswerKind::kForeign) {
          ++foreign_answers;
          log.warn("foreign_answer", "ignored a hello answer ($PAUVA) for vehicle nonce " +
                                         auv::link::nonce_prefix(answer->vehicle_nonce) + ", bridge nonce " +
                                         auv::link::nonce_prefix(answer->bridge_nonce) +
                                         ": not this run's (a recording of another run?)");
        } else if (kind == auv::link::AnswerKind::kEstablished) {
          auth = handshake->session_auth();
          faults.set_auth(auth);
          std::cerr << info.name << ": handshake: the bridge answered (bridge nonce "
                    << auv::link::nonce_prefix(answer->bridge_nonce)
                    << "): tick sentences are tagged under the session key" << std::endl;
        }
        return;
      }
      if (!d) {
        ++unexpected;
        log.warn("unexpected",
                 "dropped a $PAUVN/$PAUVS/$PAUVH on the vehicle's side (an echo on the line?), or a "
                 "$PAUVA on a link without a key");
      } else if (d->seq == plant.seq() && ticks.awaiting_answer()) {
        auv::msg::RudderCommand c = auv::bridge::to_command(*d, mission.vehicle_id);
        c.delta(faults.demand(d->seq, c.delta()));
        if (!plant.accept(c)) return;
        cmd = c;
        ++demands;
        if (d->failsafe) ++failsafe_demands;
        act(ticks.answered(auv::monotonic_s()));
      } else {
        ++stale;  // a repeated demand of an earlier tick (the bridge answered a repeated PAUVN)
      }
    };
    // The lines another run's bridge sent (--replay-lines), then the link's.
    const auto read_input = [&](std::chrono::milliseconds wait) {
      if (!injected.empty()) {
        const std::string bytes = std::move(injected);
        injected.clear();
        for (const auto& in : injected_reader.feed(bytes, true)) take(in);
        return;
      }
      std::string error;
      for (const auto& in : auv::link::read_sentences(*transport, reader, wait, &error)) take(in);
      if (!error.empty()) log.warn("link", error);
    };
    if (handshake) {
      std::cerr << info.name << ": handshake: vehicle nonce " << auv::link::nonce_prefix(handshake->vehicle_nonce())
                << ", hello every 250 ms until the bridge answers" << std::endl;
      if (const std::string r = faults.replay_sent(auv::emulator::kHelloPhase); !r.empty()) send(r);
      injected += faults.replay_received(auv::emulator::kHelloPhase);
      double hello_at_s = auv::monotonic_s();
      while (!auv::stop_requested() && !handshake->established()) {
        if (auv::monotonic_s() >= hello_at_s) {
          send(hello);
          faults.record(auv::emulator::kHelloPhase, true, hello);
          hello_at_s = auv::monotonic_s() + 0.25;
        }
        const double in_s = hello_at_s - auv::monotonic_s();
        read_input(
            std::max(1ms, std::chrono::milliseconds(static_cast<long long>(std::ceil(1e3 * std::max(0.0, in_s))))));
      }
    }
    if (!auv::stop_requested()) act(ticks.start(auv::monotonic_s()));
    while (!auv::stop_requested() && !ticks.done()) {
      const double in_s = std::min(ticks.next_event_s() - auv::monotonic_s(), 0.25);
      const auto wait =
          std::max(1ms, std::chrono::milliseconds(static_cast<long long>(std::ceil(1e3 * std::max(0.0, in_s)))));
      read_input(wait);
      act(ticks.on_time(auv::monotonic_s()));
    }
    faults.join();  // bounded: the flood stops by itself (or on SIGTERM)
    std::cerr << info.name << ": " << plant.seq() << " ticks flown, " << demands << " demands applied ("
              << failsafe_demands << " failsafe), " << watchdog_ticks << " ticks without a demand, "
              << plant.failsafe_ticks() << " watchdog failsafe ticks, " << stale << " repeated demands, " << unexpected
              << " unexpected sentences, " << send_failures << " send failures, " << foreign_answers
              << " hello answers of another run ignored\n"
              << info.name << ": dropped lines: " << dropped.total() << " (" << dropped.summary() << ")";
    if (realtime) std::cerr << ", max tick lateness " << static_cast<long long>(1e6 * ticks.max_lateness_s()) << " us";
    std::cerr << std::endl;
    while (!auv::stop_requested()) std::this_thread::sleep_for(100ms);
    return auv::kExitOk;
  } catch (const auv::link::LinkError& e) {
    std::cerr << info.name << ": link: " << e.what() << std::endl;
    return auv::kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << info.name << ": " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

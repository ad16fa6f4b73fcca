// auv_vehicle_emulator: plays the vehicle at the far end of auv_bridge's link, with the plant core
// of auv_plant, so a hardware-in-the-loop run can be flown and compared on one machine. It speaks
// only the link protocol (docs/vehicle-protocol.md); it joins no DDS domain.
#include <chrono>
#include <cmath>
#include <deque>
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
#include "fault_injection.hpp"
#include "line_assembler.hpp"
#include "link_config.hpp"
#include "link_transport.hpp"
#include "plant_logic.hpp"
#include "vehicle_ticks.hpp"
#include "vehicle_emulator_info.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// Sends spec.rate_per_s junk datagrams per second for spec.seconds on the vehicle's own socket (UDP
// send is safe beside the main thread's), paced on the monotonic clock; stops by itself.
void run_flood(auv::link::Transport& transport, const auv::emulator::FloodSpec& spec, const std::string& name) {
  std::cerr << name << ": flood: sending " << spec.rate_per_s << " junk datagrams/s for " << spec.seconds
            << " s from tick " << spec.tick << std::endl;
  const auto t0 = Clock::now();
  const auto end = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(spec.seconds));
  std::uint64_t sent = 0, failed = 0;
  std::string err;
  auto next = t0;
  while (!auv::stop_requested()) {
    const auto now = Clock::now();
    if (now >= end) break;
    const auto due = static_cast<std::uint64_t>(spec.rate_per_s * std::chrono::duration<double>(now - t0).count());
    for (; sent < due; ++sent)
      if (!transport.send(auv::emulator::junk_datagram(sent), err)) ++failed;
    next += 1ms;
    std::this_thread::sleep_until(next);
  }
  const double took = std::chrono::duration<double>(Clock::now() - t0).count();
  std::cerr << name << ": flood: sent " << sent << " datagrams in " << took << " s (" << (took > 0 ? sent / took : 0)
            << " datagrams/s), " << failed << " not sent" << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = auv::vehicle_emulator_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  auv::MissionConfig mission = auv::load_mission_or_exit(cli, info.name);
  auv::link::LinkConfig link;
  try {
    link = auv::link::load_link_config(auv::link::resolve_link_path(cli.value_or("link", "udp")));
  } catch (const auv::ConfigError& e) {
    std::cerr << info.name << ": configuration error: " << e.what() << "\n";
    return auv::kExitConfigError;
  }
  auv::apply_clock_option(cli, mission);
  if (auto d = cli.value("device")) {
    if (link.transport != auv::link::TransportKind::kSerial) cli.usage_error("--device needs a serial link file");
    link.vehicle_device = *d;
  }
  const std::optional<auv::link::LinkKey> key = auv::link::load_key_or_exit(cli, link, info.name);
  std::vector<auv::emulator::Attack> attacks;
  std::optional<auv::emulator::FloodSpec> flood;
  try {
    if (auto a = cli.value("attack")) attacks = auv::emulator::parse_attacks(*a);
    if (auto f = cli.value("flood")) flood = auv::emulator::parse_flood(*f);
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
    auv::link::SentenceReader reader(link.max_line_length, key ? &*key : nullptr);
    std::optional<auv::link::Authenticator> signer;
    if (key) signer.emplace(*key);
    auv::link::Authenticator* const auth = signer ? &*signer : nullptr;
    auv::link::ErrorCounts dropped;
    std::uint64_t demands = 0, failsafe_demands = 0, stale = 0, unexpected = 0, watchdog_ticks = 0, send_failures = 0;
    const bool realtime = mission.clock == auv::ClockMode::kRealtime;
    // Fault injection: a key that is not the link's (bad tags), the lines of the last ticks (replay).
    auv::link::Authenticator other_key(auv::link::LinkKey::from_hex("5a5a5a5a5a5a5a5a5a5a5a5a5a5a5a5a"));
    std::deque<std::string> sent_lines;
    struct Joined {  // the flood's thread, joined however this scope is left (it stops by itself)
      std::thread t;
      ~Joined() {
        if (t.joinable()) t.join();
      }
    } flooder;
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
    auv::plant::TickRules rules;
    rules.realtime = realtime;
    rules.period_s = mission.sample_period_s;
    rules.ticks = mission.ticks;
    rules.report_period_s = auv::plant::kForever;
    rules.fly_handshake_answer = true;
    auv::plant::VehicleTicks ticks(rules);
    std::string lines;  // the tick in hand's sentences, as sent
    std::optional<auv::msg::RudderCommand> cmd;
    const auto act = [&](const auv::plant::TickActions& a) {
      if (a.fly_missing) {
        ++watchdog_ticks;
        log.warn("missed", "no rudder demand for tick " + std::to_string(plant.seq()) + " in time: the vehicle's watchdog decides");
      }
      if (a.fly || a.fly_missing) plant.advance(a.fly ? &*cmd : nullptr);
      cmd.reset();
      if (a.resend) send(lines);
      if (!a.publish || a.resend) return;
      const std::uint64_t k = plant.seq();
      auv::link::NavSentence nav = auv::bridge::to_nav(plant.state());
      for (const auto& at : attacks)
        if (at.tick == k && at.kind == auv::emulator::AttackKind::kGlitch) nav.x_m += auv::emulator::kForgedOffset_m;
      lines = auv::link::encode(nav, auth) + auv::link::encode(auv::bridge::to_sentence(plant.contact()), auth);
      send(lines);
      sent_lines.push_back(lines);
      if (sent_lines.size() > 6) sent_lines.pop_front();
      for (const auto& at : attacks) {
        if (at.tick != k) continue;
        const std::string extra = auv::emulator::attack_lines(
            at.kind, auv::bridge::to_nav(plant.state()), lines, sent_lines.size() == 6 ? sent_lines.front() : "", auth,
            other_key);
        if (!extra.empty()) send(extra);
        std::cerr << info.name << ": fault injection: " << auv::emulator::to_string(at.kind) << " at tick " << k << std::endl;
      }
      if (flood && flood->tick == k && !flooder.t.joinable())
        flooder.t = std::thread([&transport, spec = *flood, name = info.name] { run_flood(*transport, spec, name); });
    };
    act(ticks.start(auv::monotonic_s()));
    while (!auv::stop_requested() && !ticks.done()) {
      const double in_s = std::min(ticks.next_event_s() - auv::monotonic_s(), 0.25);
      const auto wait = std::max(1ms, std::chrono::milliseconds(static_cast<long long>(std::ceil(1e3 * std::max(0.0, in_s)))));
      auv::link::ReadResult r = transport->receive(wait);
      if (r.status == auv::link::ReadResult::Status::kError) log.warn("link", r.error);
      if (r.status == auv::link::ReadResult::Status::kData) {
        std::vector<auv::link::Received> got;
        auv::link::for_each_chunk(r, [&](std::string_view chunk, bool packet_end) {
          for (auto& g : reader.feed(chunk, packet_end)) got.push_back(std::move(g));
        });
        for (const auto& in : got) {
          if (!in.sentence) {
            dropped.add(in.error);
            log.warn(auv::link::to_string(in.error), std::string("dropped a line from the bridge (") +
                                                         auv::link::to_string(in.error) + "): " + in.detail);
            continue;
          }
          const auto* d = std::get_if<auv::link::DemandSentence>(&*in.sentence);
          if (!d) {
            ++unexpected;
            log.warn("unexpected", "dropped a $PAUVN/$PAUVS on the vehicle's side (an echo on the line?)");
          } else if (d->seq == plant.seq() && ticks.awaiting_answer()) {
            const auv::msg::RudderCommand c = auv::bridge::to_command(*d, mission.vehicle_id);
            if (!plant.accept(c)) continue;
            cmd = c;
            ++demands;
            if (d->failsafe) ++failsafe_demands;
            act(ticks.answered(auv::monotonic_s()));
          } else {
            ++stale;  // a repeated demand of an earlier tick (the bridge answered a repeated PAUVN)
          }
        }
      }
      act(ticks.on_time(auv::monotonic_s()));
    }
    if (flooder.t.joinable()) flooder.t.join();  // bounded: the flood stops by itself (or on SIGTERM)
    std::cerr << info.name << ": " << plant.seq() << " ticks flown, " << demands << " demands applied ("
              << failsafe_demands << " failsafe), " << watchdog_ticks << " ticks without a demand, "
              << plant.failsafe_ticks() << " watchdog failsafe ticks, " << stale << " repeated demands, "
              << unexpected << " unexpected sentences, " << send_failures << " send failures\n"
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

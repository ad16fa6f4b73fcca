// auv_plant: the simulated vehicle as a DDS process. Each tick it publishes the vehicle state and
// the sonar contact, waits for that tick's rudder command, and integrates one sample period.
// Lockstep: the next tick starts when the command arrives. Realtime: ticks on the monotonic clock.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "auv/common/angles.hpp"
#include "auv/common/node.hpp"
#include "auv/common/runtime.hpp"
#include "plant_logic.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

auv::ProgramInfo program_info() {
  auv::ProgramInfo p;
  p.name = "auv_plant";
  p.summary = "the simulated AUV (paper Eq. 17 + kinematics + current + actuator), as a DDS process";
  p.usage = "auv_plant MISSION [--clock lockstep|realtime] [options]";
  p.description =
      "MISSION is a name in config/missions/ or a path to a mission file. Each tick k the plant\n"
      "publishes auv/state and auv/target with seq k, waits for auv/rudder of seq k, and applies it\n"
      "over [kT, (k+1)T). lockstep: tick k+1 starts as soon as rudder(k) arrives (state(k) is sent\n"
      "again every 250 ms while waiting). realtime: ticks at absolute deadlines k*T on the monotonic\n"
      "clock. A missing command is held for one tick, then the rudder goes neutral and the failsafe\n"
      "bit is set in auv/state until commands return. After the last tick it keeps its last state\n"
      "published until stopped (SIGINT/SIGTERM). Exit codes: 0 stopped, 1 failure, 2 bad configuration.";
  p.interface =
      "auv_plant (the auv_bridge offers exactly the same interface)\n"
      "  writes auv/state      auv::msg::VehicleState    profile state_writer   every tick\n"
      "  writes auv/target     auv::msg::TargetContact   profile target_writer  every tick\n"
      "  reads  auv/rudder     auv::msg::RudderCommand   profile rudder_reader  seq k answers tick k;\n"
      "                                                  deadline (1.5 T) -> hold one tick, then failsafe\n"
      "  files  MISSION (sections mission, vehicle, plant) and the vehicle file it names\n";
  p.example = std::string("# auv_plant reads the sections mission, vehicle and plant:\n") +
              auv::example_mission_yaml();
  p.options = auv::node_cli_options();
  p.options.insert(p.options.begin(),
                   auv::clock_cli_option());
  p.options.push_back({"timing", "FILE", "after the last tick, write seq,state_pub_mono_ns,rudder_rx_mono_ns "
                                         "per tick to FILE (CLOCK_MONOTONIC; 0: no command; for benchmarks)"});
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = program_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  auv::NodeSetup setup = auv::setup_node(cli, info.name);
  auv::apply_clock_option(cli, setup.mission);
  const auv::MissionConfig& mission = setup.mission;
  // --timing: when state(k) was first published and when rudder(k) was taken (benchmarks only).
  const std::optional<std::string> timing_file = cli.value("timing");
  struct TickTimes {
    std::uint64_t seq;
    std::int64_t state_pub_ns, rudder_rx_ns;
  };
  std::vector<TickTimes> timing;
  if (timing_file) timing.reserve(mission.ticks);
  auv::install_stop_handlers();
  auv::RateLimitedLog log(info.name);
  try {
    auv::dds::Participant participant(setup.dds, "auv_plant");
    auv::dds::Signal signal;
    auv::dds::Writer<auv::msg::VehicleState> state_writer(participant);
    auv::dds::Writer<auv::msg::TargetContact> target_writer(participant);
    auv::dds::Reader<auv::msg::RudderCommand> rudder_reader(participant, signal);
    auv::plant::PlantLogic plant(mission, rudder_reader.deadline_s());

    // Start gate: every reader of our topics must be matched, or tick 0 may not reach it.
    const int extra = setup.with_recorder ? 1 : 0;
    if (!auv::wait_for_readers(state_writer, 2 + extra, setup.startup_timeout) ||
        !auv::wait_for_readers(target_writer, 1 + extra, setup.startup_timeout))
      log.warn("startup", "not every reader of auv/state and auv/target is there after the start-up "
                          "timeout; starting anyway");
    // A writer that has matched a reader does not mean the reader has matched it back yet: the
    // first sample on such a path waits for a heartbeat to be repaired (50-150 ms seen, on any hop).
    // So tick 0 goes out once before the mission starts, and the mission starts when every reader
    // has acknowledged it and the loop has closed on it (rudder(0) is back): every path is then open.
    // A repeated tick is answered the same, so the repeat at tick 0 changes nothing.
    state_writer.write(plant.state());
    target_writer.write(plant.contact());
    const auto handshake_until = Clock::now() + setup.startup_timeout;
    while (!auv::stop_requested() && Clock::now() < handshake_until &&
           !(state_writer.wait_for_acknowledgments(100ms) && target_writer.wait_for_acknowledgments(100ms))) {
    }
    bool loop_closed = false;
    while (!auv::stop_requested() && !loop_closed && Clock::now() < handshake_until) {
      signal.wait_until(std::min(handshake_until, Clock::now() + 100ms));
      while (auto m = rudder_reader.take()) loop_closed = loop_closed || plant.accept(*m);
    }
    if (!loop_closed && !auv::stop_requested())
      log.warn("startup", "no rudder command for tick 0 within the start-up timeout; starting anyway");
    const std::int64_t tick0_ns = auv::monotonic_ns();  // the mission clock starts with every path open

    const bool realtime = mission.clock == auv::ClockMode::kRealtime;
    const auto period = std::chrono::nanoseconds(static_cast<std::int64_t>(mission.sample_period_s * 1e9));
    auv::PeriodicClock clock(tick0_ns, period.count());
    auv::LockstepAckWindow ack_window(!realtime);
    std::cerr << "auv_plant: flying " << mission.name << " (" << mission.ticks << " ticks, "
              << auv::to_string(mission.clock) << " clock, domain " << setup.dds.domain_id << ")"
              << std::endl;

    while (!auv::stop_requested() && plant.seq() < mission.ticks) {
      if (realtime) clock.sleep_until_tick(plant.seq());
      ack_window.before_tick(state_writer, plant.seq());
      const auv::msg::VehicleState state = plant.state();
      const auv::msg::TargetContact contact = plant.contact();
      if (timing_file) timing.push_back({plant.seq(), auv::monotonic_ns(), 0});
      state_writer.write(state);
      target_writer.write(contact);

      // Wait for this tick's command: realtime until just before the next tick is due,
      // lockstep for as long as the command takes (state re-sent every 250 ms meanwhile).
      const auto now = Clock::now();
      const auto until = realtime
          ? now + std::chrono::nanoseconds(clock.tick_time_ns(plant.seq() + 1) - auv::monotonic_ns()) - 2ms
          : now + std::chrono::seconds(3600);
      auto resend_at = now + 250ms;
      std::optional<auv::msg::RudderCommand> cmd;
      while (!cmd && !auv::stop_requested()) {
        while (auto m = rudder_reader.take()) {
          if (plant.accept(*m)) cmd = *m;
          else if (m->seq() == plant.seq()) log.warn("reject", "rejected a rudder command (NaN, inf or beyond 90 deg)");
        }
        if (cmd) {
          if (timing_file) timing.back().rudder_rx_ns = auv::monotonic_ns();
          break;
        }
        const auto t = Clock::now();
        if (t >= until) break;
        if (!realtime && t >= resend_at) {
          state_writer.write(state);
          target_writer.write(contact);
          resend_at = t + 250ms;
        }
        signal.wait_until(std::min(until, realtime ? until : resend_at));
      }
      if (auv::stop_requested()) break;
      if (!cmd) log.warn("missed", "no rudder command for tick " + std::to_string(plant.seq()) + " in time");
      plant.advance(cmd ? &*cmd : nullptr);
    }
    std::cerr << "auv_plant: " << plant.seq() << " ticks flown, " << plant.failsafe_ticks()
              << " failsafe ticks, " << plant.rejected() << " rejected commands, "
              << rudder_reader.deadline_misses() << " rudder deadline misses";
    if (realtime) std::cerr << ", max tick lateness " << clock.max_lateness_ns() / 1000 << " us";
    std::cerr << std::endl;
    if (timing_file) {
      std::string csv = "seq,state_pub_mono_ns,rudder_rx_mono_ns\n";
      for (const TickTimes& t : timing)
        csv += std::to_string(t.seq) + "," + std::to_string(t.state_pub_ns) + "," + std::to_string(t.rudder_rx_ns) + "\n";
      auv::write_file_atomically(*timing_file, csv);
    }
    // Stay on the bus until stopped, so readers keep the last state and the run ends cleanly.
    while (!auv::stop_requested()) signal.wait_until(Clock::now() + 100ms);
    return auv::kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "auv_plant: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

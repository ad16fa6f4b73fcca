#include "recorder_intake.hpp"

#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "auv/common/runtime.hpp"

namespace auv::recorder {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

namespace {
const char* const kFlightProfile = "recorder_reader";
}  // namespace

SampleIntake::SampleIntake(dds::Participant& participant, dds::Signal& signal, std::uint32_t vehicle_id)
    : vehicle_id_(vehicle_id),
      states_(participant, signal, kFlightProfile),
      targets_(participant, signal, kFlightProfile),
      refs_(participant, signal, kFlightProfile),
      rudders_(participant, signal, kFlightProfile),
      events_(participant, signal),
      counters_(participant, signal),
      vehicle_side_(participant, AnnouncedWriters::vehicle_sides(), vehicle_id),
      guidance_(participant, {"auv_guidance"}, vehicle_id),
      mpc_(participant, {"auv_mpc"}, vehicle_id),
      processes_(participant, AnnouncedWriters::loop_processes(), vehicle_id) {}

void SampleIntake::take_flight(TickAssembler& assembler, Health& health, double now_s, std::int64_t now_ns) {
  while (auto m = states_.take_sample())
    if (vehicle_side_.admits(m->writer, health, m->msg.seq(), "a state"))
      assembler.on_state(m->msg, dds::writer_id(m->writer), now_s, now_ns);
  while (auto m = targets_.take_sample())
    if (vehicle_side_.admits(m->writer, health, m->msg.seq(), "a target contact")) assembler.on_contact(m->msg);
  while (auto m = refs_.take_sample())
    if (guidance_.admits(m->writer, health, m->msg.seq(), "a heading reference")) assembler.on_ref(m->msg);
  while (auto m = rudders_.take_sample())
    if (mpc_.admits(m->writer, health, m->msg.seq(), "a rudder command"))
      assembler.on_rudder(m->msg, now_ns, dds::writer_id(m->writer));
}

void SampleIntake::drain_flight(TickAssembler& assembler, Health& health, dds::Signal& signal,
                                std::chrono::milliseconds grace) {
  const auto until = std::chrono::steady_clock::now() + grace;
  while (std::chrono::steady_clock::now() < until) {
    signal.wait_until(until);
    take_flight(assembler, health, monotonic_s(), monotonic_ns());
  }
}

void SampleIntake::take_reports(MissionLog& log, Health& health, MissionEnding& ending) {
  while (auto s = counters_.take_sample())
    if (s->msg.vehicle_id() == vehicle_id_ && processes_.admits(s->writer, health, s->msg.seq(), "counters"))
      log.set_process_counters(s->msg);
  while (auto s = events_.take_sample()) {
    const msg::MissionEvent* m = &s->msg;
    if (m->vehicle_id() != vehicle_id_) continue;
    if (!processes_.admits(s->writer, health, m->seq(), "an event (" + m->code().to_string() + ")")) continue;
    log.write_event(*m);
    ending.on_event(*m);
  }
}

// The once-a-second counters may carry the last tick before it was answered (a realtime vehicle
// side's last demand is up to a period later), so they do not end the wait. A process whose final
// figures did not come is named, and marked "final": false in metrics.json.
void SampleIntake::wait_for_final_counters(MissionLog& log, Health& health, MissionEnding& ending, dds::Signal& signal,
                                           std::uint64_t last_seq) {
  const auto counters_until = Clock::now() + 2s;
  while (!log.metrics().counters_not_final(last_seq, ending.aborted()).empty() && Clock::now() < counters_until) {
    signal.wait_until(Clock::now() + kFallbackPeriod);
    take_reports(log, health, ending);
  }
  for (const std::string& source : log.metrics().counters_not_final(last_seq, ending.aborted()))
    std::cout << "auv_recorder: metrics.json: the counters of " << source
              << " are not its final figures (none came within 2 s of the end)" << std::endl;
}

std::uint64_t SampleIntake::rejected() const {
  return vehicle_side_.rejected() + guidance_.rejected() + mpc_.rejected() + processes_.rejected();
}

int preflight(const NodeSetup& setup) {
  const MissionConfig& mission = setup.mission;
  install_stop_handlers();
  try {
    dds::DdsOptions dds = setup.dds;
    dds.user_data = announce("auv_preflight", mission.vehicle_id);
    dds::Participant participant(dds, "auv_recorder");  // its identity, under DDS-Security
    // Discovery on one host answers in milliseconds, but a loaded machine can take longer: look
    // for up to 1 s, and stop as soon as the vehicle is seen served.
    dds::Signal signal;
    std::string served;
    const auto until = Clock::now() + 1s;
    while (served.empty() && Clock::now() < until && !stop_requested()) {
      signal.wait_until(Clock::now() + 100ms);
      for (const char* program : {"auv_plant", "auv_bridge", "auv_replay", "auv_guidance", "auv_mpc"}) {
        const std::string who = earlier_peer(participant, mission.vehicle_id, {program});
        if (!who.empty()) served += (served.empty() ? "" : ", ") + who;
      }
    }
    if (served.empty()) return kExitOk;
    std::cerr << "auv_recorder: preflight: vehicle " << mission.vehicle_id << " is already served on DDS domain "
              << setup.dds.domain_id << " by " << served << "; one vehicle has one set of processes" << std::endl;
    return kExitRefused;
  } catch (const std::exception& e) {
    std::cerr << "auv_recorder: preflight: " << e.what() << std::endl;
    return kExitFailure;
  }
}

void keep_mission_file(const MissionConfig& mission, const std::string& out_dir) {
  std::ifstream src(mission.file);
  std::ostringstream text;
  text << src.rdbuf();
  write_file_atomically(out_dir + "/mission.yaml", text.str());
}

}  // namespace auv::recorder

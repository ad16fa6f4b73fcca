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

std::int64_t system_clock_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}
template <typename Msg>
std::uint16_t channel_of(MissionRecording& recording) {
  return recording.add_topic(dds::TopicTraits<Msg>::kName, dds::type_name<Msg>());
}
}  // namespace

SampleIntake::SampleIntake(dds::Participant& participant, dds::Signal& signal, std::uint32_t vehicle_id,
                           MissionRecording& recording, const ExpectedPeers& expected)
    : vehicle_id_(vehicle_id),
      recording_(recording),
      state_channel_(channel_of<msg::VehicleState>(recording)),
      target_channel_(channel_of<msg::TargetContact>(recording)),
      ref_channel_(channel_of<msg::HeadingReference>(recording)),
      rudder_channel_(channel_of<msg::RudderCommand>(recording)),
      event_channel_(channel_of<msg::MissionEvent>(recording)),
      counters_channel_(channel_of<msg::ProcessCounters>(recording)),
      states_(participant, signal, kFlightProfile),
      targets_(participant, signal, kFlightProfile),
      refs_(participant, signal, kFlightProfile),
      rudders_(participant, signal, kFlightProfile),
      events_(participant, signal),
      counters_(participant, signal),
      vehicle_side_(participant, AnnouncedWriters::vehicle_sides(), vehicle_id),
      guidance_(participant, {"auv_guidance"}, vehicle_id, "", expected),
      mpc_(participant, {"auv_mpc"}, vehicle_id, "", expected),
      processes_(participant, AnnouncedWriters::loop_processes(), vehicle_id, "auv_recorder", expected) {}

// mission.mcap: log time = when DDS received the sample, publish time = its source timestamp, both
// on Fast DDS's clock (the system clock); the bytes are those of the wire (dds::wire_payload).
template <typename Msg>
void SampleIntake::record(std::uint16_t channel, const typename dds::Reader<Msg>::Sample& s) {
  const std::int64_t received = s.reception_timestamp_ns > 0 ? s.reception_timestamp_ns : system_clock_ns();
  recording_.write(channel, s.writer_sequence, received, s.source_timestamp_ns, dds::wire_payload(s.msg));
}

void SampleIntake::take_flight(TickAssembler& assembler, Health& health, double now_s, std::int64_t now_ns) {
  while (auto m = states_.take_sample()) {
    if (!vehicle_side_.admits(m->writer, health, m->msg.seq(), "a state")) continue;
    record<msg::VehicleState>(state_channel_, *m);
    assembler.on_state(m->msg, dds::writer_id(m->writer), now_s, now_ns);
  }
  while (auto m = targets_.take_sample()) {
    if (!vehicle_side_.admits(m->writer, health, m->msg.seq(), "a target contact")) continue;
    record<msg::TargetContact>(target_channel_, *m);
    assembler.on_contact(m->msg);
  }
  while (auto m = refs_.take_sample()) {
    if (!guidance_.admits(m->writer, health, m->msg.seq(), "a heading reference")) continue;
    record<msg::HeadingReference>(ref_channel_, *m);
    assembler.on_ref(m->msg);
  }
  while (auto m = rudders_.take_sample()) {
    if (!mpc_.admits(m->writer, health, m->msg.seq(), "a rudder command")) continue;
    record<msg::RudderCommand>(rudder_channel_, *m);
    assembler.on_rudder(m->msg, now_ns, dds::writer_id(m->writer));
  }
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
  // A process speaks for itself only (report_refused); what is refused is said and counted.
  const auto speaks_for_itself = [&](const auto& sample, const std::string& what) {
    const std::string why = report_refused(sample.msg.source().to_string(), processes_.program_of(sample.writer),
                                           processes_.from_self(sample.writer));
    if (why.empty()) return true;
    ++refused_reports_;
    health.warn(sample.msg.seq(), "report_refused",
                "dropped " + what + " of tick " + std::to_string(sample.msg.seq()) + ": " + why);
    return false;
  };
  while (auto s = counters_.take_sample()) {
    if (s->msg.vehicle_id() != vehicle_id_ || !processes_.admits(s->writer, health, s->msg.seq(), "counters")) continue;
    if (!speaks_for_itself(*s, "counters")) continue;
    record<msg::ProcessCounters>(counters_channel_, *s);
    log.set_process_counters(s->msg);
  }
  while (auto s = events_.take_sample()) {
    const msg::MissionEvent* m = &s->msg;
    if (m->vehicle_id() != vehicle_id_) continue;
    const std::string what = "an event (" + m->code().to_string().substr(0, 64) + ")";
    if (!processes_.admits(s->writer, health, m->seq(), what) || !speaks_for_itself(*s, what)) continue;
    record<msg::MissionEvent>(event_channel_, *s);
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
  return vehicle_side_.rejected() + guidance_.rejected() + mpc_.rejected() + processes_.rejected() + refused_reports_;
}

int preflight(const NodeSetup& setup) {
  const MissionConfig& mission = setup.mission;
  install_stop_handlers();
  try {
    dds::DdsOptions dds = setup.dds;
    dds.user_data = announce("auv_preflight", mission.vehicle_id);
    dds::Participant participant(dds, "auv_recorder");  // its identity, under DDS-Security
    // Discovery on one host answers in milliseconds, but a loaded machine can take longer: look
    // for up to 1 s, and stop as soon as the vehicle is seen served. Another launch's preflight
    // that started earlier counts too: of launches at the same instant exactly one goes on (the
    // earliest; ties: the smaller GUID prefix), the others start nothing. Under DDS-Security a peer
    // counts once its handshake has ended (seconds): those under way are waited for, up to 10 s.
    dds::Signal signal;
    std::string served;
    const auto until = Clock::now() + 1s, until_authenticated = Clock::now() + 10s;
    while (
        served.empty() && !stop_requested() &&
        (Clock::now() < until || (participant.awaiting_authentication() > 0 && Clock::now() < until_authenticated))) {
      signal.wait_until(Clock::now() + 100ms);
      for (const char* program :
           {"auv_plant", "auv_bridge", "auv_replay", "auv_guidance", "auv_mpc", "auv_preflight"}) {
        const std::string who = earlier_peer(participant, mission.vehicle_id, {program});
        if (!who.empty())
          served +=
              (served.empty() ? "" : ", ") + (std::string(program) == "auv_preflight" ? "another launch: " + who : who);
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

// What auv_recorder reads, and from whom: the four flight topics each from the programs of this
// vehicle that write them, the events and counters from any of its loop processes. A sample of
// another participant (announcing nothing, or another program) is not the flight's: dropped,
// counted and said on health. DDS in, assembler and mission log out; the rules are theirs.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "auv/common/dds.hpp"
#include "auv/common/health.hpp"
#include "auv/common/node.hpp"
#include "auv/common/vehicle_side.hpp"
#include "mission_log.hpp"
#include "mission_mcap.hpp"
#include "recorder_logic.hpp"
#include "tick_assembler.hpp"

namespace auv::recorder {

class SampleIntake {
 public:
  // Every sample admitted as the flight's also goes to recording, as it came (mission.mcap).
  // expected: the guidance and MPC the launcher started (AUV_EXPECTED_PEERS); only they count.
  SampleIntake(dds::Participant& participant, dds::Signal& signal, std::uint32_t vehicle_id,
               MissionRecording& recording, const ExpectedPeers& expected = {});
  // The flight's samples that arrived, into the assembler (now: when they were taken).
  void take_flight(TickAssembler& assembler, Health& health, double now_s, std::int64_t now_ns);
  // An early end (an abort said by one process) can overtake the samples another wrote just before
  // it: guidance aborts on tick k's state while the plant's contact of tick k is still on its way.
  // Takes the flight's samples for grace longer, so the rows kept are whole where they can be.
  void drain_flight(TickAssembler& assembler, Health& health, dds::Signal& signal, std::chrono::milliseconds grace);
  // The processes' counters and events, while the mission flies and after (the final ones), into
  // the log; an abort event ends the mission, when it is still in progress.
  void take_reports(MissionLog& log, Health& health, MissionEnding& ending);
  // Each process publishes its final figures once it has handled the last tick (or stops): waits
  // for those, at most 2 s, so metrics.json holds them, and names a process whose did not come.
  void wait_for_final_counters(MissionLog& log, Health& health, MissionEnding& ending, dds::Signal& signal,
                               std::uint64_t last_seq);
  // Samples dropped as not from this vehicle's processes.
  std::uint64_t rejected() const;

 private:
  template <typename Msg>
  void record(std::uint16_t channel, const typename dds::Reader<Msg>::Sample& s);
  std::uint32_t vehicle_id_;
  MissionRecording& recording_;
  // The channel of each topic in mission.mcap.
  std::uint16_t state_channel_, target_channel_, ref_channel_, rudder_channel_, event_channel_, counters_channel_;
  dds::Reader<msg::VehicleState> states_;
  dds::Reader<msg::TargetContact> targets_;
  dds::Reader<msg::HeadingReference> refs_;
  dds::Reader<msg::RudderCommand> rudders_;
  dds::Reader<msg::MissionEvent> events_;
  dds::Reader<msg::ProcessCounters> counters_;
  AnnouncedWriters vehicle_side_, guidance_, mpc_, processes_;
  std::uint64_t refused_reports_ = 0;  // events and counters naming another source than their writer
};

// Between notifications, drain anyway this often: the first sample of a run sometimes comes with no
// listener notification (seen as tick 0 taken at the next periodic drain), and this bounds that.
// Not shorter: each wake-up costs CPU (at 10 ms the recorder woke 100 times a second, most of a
// realtime vehicle's CPU per tick), and a row waits a second for its samples anyway (grace_s).
constexpr auto kFallbackPeriod = std::chrono::milliseconds(100);

// --preflight: before a launch, is this vehicle already served on the domain (another launch of
// it)? 0 when not, 5 (said on stderr) when it is.
int preflight(const NodeSetup& setup);

// out_dir/mission.yaml: the mission file as flown, beside its log.
void keep_mission_file(const MissionConfig& mission, const std::string& out_dir);

}  // namespace auv::recorder

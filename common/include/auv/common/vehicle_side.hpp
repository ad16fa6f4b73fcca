// The rules that keep one source of truth per vehicle: auv_plant and auv_bridge are the only
// writers of a vehicle's auv/state, so before writing anything each checks that no other vehicle
// side flies that vehicle and that no flight of it is in progress (a restarted auv_plant would fly
// it again from tick 0 at the initial position: it refuses instead). Every process announces who it
// is in discovery (announce()), which is how the vehicle sides see each other.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "auv/common/dds.hpp"
#include "auv/common/health.hpp"

namespace auv {

// What a process announces of itself in discovery (DDS USER_DATA), as text:
// "auv program=auv_plant vehicle=1 host=name pid=123 started_ns=1765... side=vehicle".
struct Announcement {
  std::string program;
  std::uint32_t vehicle_id = 0;
  std::string host;
  long pid = 0;
  std::int64_t started_ns = 0;  // CLOCK_REALTIME at start: comparable between hosts
  bool vehicle_side = false;    // auv_plant, auv_bridge or auv_replay
};
std::string announce(const std::string& program, std::uint32_t vehicle_id);
std::optional<Announcement> parse_announcement(const std::string& user_data);
// This process's start time as announce() gives it.
std::int64_t process_started_ns();

// Another live process of this vehicle that runs one of these programs and started before this
// one (ties: the smaller GUID prefix), described for a person ("auv_mpc (pid 12, started 3.2 s
// before this one)"); "" when there is none. One on this host whose process is gone (killed:
// discovery keeps it until its lease expires) does not count.
std::string earlier_peer(const dds::Participant& participant, std::uint32_t vehicle_id,
                         const std::vector<std::string>& programs);

// The processes a launcher started for this vehicle, by program: their pids on this host, from
// AUV_EXPECTED_PEERS ("auv_guidance=13 auv_mpc=14", exported by run_mission.sh to the recorder
// and the vehicle side it starts after them). Empty when unset: started by hand, nothing expected.
using ExpectedPeers = std::map<std::string, long>;
// Parses that text; throws std::invalid_argument naming what is wrong.
ExpectedPeers parse_expected_peers(const std::string& text);

// Without DDS-Security an announcement is a claim anyone can copy, so a claim that cannot be the
// truth is a conflict: a program of this vehicle that two live participants announce (one vehicle
// has one guidance and one MPC; several recorders may listen), or that a participant announces which is not the
// process the launcher started for it (another pid or host than expected). Described for a person
// ("" when there is none). Killed processes on this host (discovery keeps them until their lease
// expires) do not count.
std::string claim_conflict(const dds::Participant& participant, std::uint32_t vehicle_id,
                           const std::vector<std::string>& programs, const ExpectedPeers& expected);

// Every vehicle is served by one set of processes: a second guidance or MPC for a vehicle already
// served refuses to start (exit 5) before writing anything. Prints why and returns true when this
// process must refuse.
bool refuse_second_instance(const dds::Participant& participant, const std::string& program, std::uint32_t vehicle_id);

// The loop's endpoints as the vehicle side (plant or bridge) sees them, for its start-up and stall
// reports ("auv/state readers: auv_guidance, auv_recorder (missing: auv_mpc); ..."), and its start
// gate: every reader of its topics matched, or at least the loop's own (guidance and the MPC; the
// recorder missing is said, not fatal).
class VehicleSideLinks {
 public:
  VehicleSideLinks(const dds::Writer<msg::VehicleState>& state, const dds::Writer<msg::TargetContact>& target,
                   const dds::Reader<msg::RudderCommand>& rudder, bool with_recorder)
      : state_(state), target_(target), rudder_(rudder), with_recorder_(with_recorder) {}
  std::string text() const;
  // Waits (at most timeout) for the readers, by the names of their processes: another reader of
  // the topics (auv_echo, auv_monitor, someone's tool) stands in for none of them. Returns "" when
  // the flight may start, with a warning in *warning when it starts without the recorder; else why
  // it cannot (for the abort).
  std::string start_gate(dds::Writer<msg::VehicleState>& state, dds::Writer<msg::TargetContact>& target,
                         std::chrono::milliseconds timeout, std::string* warning) const;

 private:
  const dds::Writer<msg::VehicleState>& state_;
  const dds::Writer<msg::TargetContact>& target_;
  const dds::Reader<msg::RudderCommand>& rudder_;
  bool with_recorder_;
  std::vector<std::string> state_readers() const;
  std::vector<std::string> target_readers() const;
};

// The writers whose samples of a topic count: those of a participant that announces itself as
// one of the programs that write the topic for this vehicle (auv/state and auv/target: auv_plant,
// auv_bridge or auv_replay; auv/heading_ref: auv_guidance; auv/rudder: auv_mpc; auv/event and auv/counters: any
// of the loop's processes), and this process itself. Another writer in the vehicle's partition (a
// tool, a second vendor's process, someone's script) is none of them however well-formed its
// samples are: they are dropped, counted, and said. Without DDS-Security an announcement is a claim
// anyone can copy; with it, the permissions say who may write a topic at all.
// For --interface: the rule above, in a line each program's text ends with.
inline const char* announced_writers_text() {
  return "  from    each topic only from this vehicle's process that writes it (by its discovery announcement);\n"
         "          another participant's samples are dropped, counted and said (unannounced_writer)\n";
}

class AnnouncedWriters {
 public:
  // expected: the processes the launcher started (only they count for their programs).
  AnnouncedWriters(const dds::Participant& participant, std::vector<std::string> programs, std::uint32_t vehicle_id,
                   std::string self_program = "", ExpectedPeers expected = {})
      : participant_(participant),
        programs_(std::move(programs)),
        vehicle_id_(vehicle_id),
        self_program_(std::move(self_program)),
        expected_(std::move(expected)) {}
  // auv_replay plays a recorded vehicle side back (its states and contacts, tick by tick).
  static std::vector<std::string> vehicle_sides() { return {"auv_plant", "auv_bridge", "auv_replay"}; }
  static std::vector<std::string> loop_processes() {
    return {"auv_plant", "auv_bridge", "auv_replay", "auv_guidance", "auv_mpc", "auv_recorder"};
  }
  // Whether a sample of this writer counts. A writer whose participant discovery has not (yet)
  // described does not count: its next sample is asked again. Nor does one whose claim cannot be
  // true: a process on this host that is gone, another pid than the launcher's, or a second live
  // participant claiming a program already admitted from another (the first one keeps it until it
  // is gone: a restarted process takes over from a killed one).
  bool admits(const eprosima::fastdds::dds::InstanceHandle_t& writer);
  // admits(), and when not, says so on health (code unannounced_writer, rate-limited): "dropped
  // <what> of tick <seq> from <describe(writer)>".
  bool admits(const eprosima::fastdds::dds::InstanceHandle_t& writer, Health& health, std::uint64_t seq,
              const std::string& what);
  std::uint64_t rejected() const { return rejected_; }
  // The program an admitted writer's participant announced ("" when not admitted; self_program for
  // this process's own samples).
  std::string program_of(const eprosima::fastdds::dds::InstanceHandle_t& writer) const;
  bool from_self(const eprosima::fastdds::dds::InstanceHandle_t& writer) const;
  // Who the writer is, for the warning: its participant's name and announcement (who), and that
  // it is none of the programs (describe).
  std::string who(const eprosima::fastdds::dds::InstanceHandle_t& writer) const;
  std::string describe(const eprosima::fastdds::dds::InstanceHandle_t& writer) const;

 private:
  const dds::Participant& participant_;
  std::vector<std::string> programs_;
  std::uint32_t vehicle_id_;
  std::string self_program_;
  ExpectedPeers expected_;
  std::map<std::string, std::string> admitted_;  // participant prefix -> the program it announced
  std::uint64_t rejected_ = 0;
  std::string why_not_;  // why the last writer refused was not admitted, when its claim was the reason
  // Why a claim of one of programs_ is not admitted ("" when it is).
  std::string claim_refused(const Announcement& a, const std::map<std::string, dds::PeerInfo>& peers);
};

class VehicleSideGuard {
 public:
  VehicleSideGuard(dds::Participant& participant, std::uint32_t vehicle_id);
  // Another vehicle side of this vehicle that started before this one (ties: the smaller GUID
  // prefix wins), described for a person; "" when there is none. One on this host whose process is
  // gone (killed: discovery keeps it until its lease expires) does not count.
  std::string earlier_vehicle_side() const;
  // earlier_vehicle_side(), or a claim_conflict() of guidance or the MPC, said on stderr by
  // program: true when this process must refuse, before it flies anything.
  bool refuse(const std::string& program, const ExpectedPeers& expected = {}) const;
  // A flight of this vehicle already in progress on the bus: guidance or the MPC hold a tick past 0
  // (their transient local samples), a vehicle side writes its state, or the recorder's last
  // counters name a tick past 0 (guidance and the MPC restarted too: only the recorder remembers). Waits until
  // guidance's writer of auv/heading_ref and the MPC's of auv/rudder are matched (by name; at most timeout), then
  // listens for window (a few of their heartbeat periods), before anything is written. "" when none; else who holds
  // which tick.
  // with_recorder: also wait for the recorder's writer of auv/counters (by name).
  std::string flight_in_progress(std::chrono::milliseconds timeout, std::chrono::milliseconds window,
                                 bool with_recorder = false);

 private:
  dds::Participant& participant_;
  std::uint32_t vehicle_id_;
};

// auv_plant's look before it writes anything: true when it must refuse to start, said on stderr:
// another vehicle side flies the vehicle, or a flight of it is in progress. In the second case its
// vehicle side is gone (else it was named) with the simulated state: flying again from tick 0
// would splice two flights into one log, so the mission is aborted (restart_refused) instead.
// timeout: how long to look for a flight's guidance and MPC (discovered in milliseconds);
// expected: the launcher's pids (AUV_EXPECTED_PEERS), so a claim conflict is judged as the start
// gate judges it.
bool restarted_plant_refuses(dds::Participant& participant, Health& health, const std::string& program,
                             std::uint32_t vehicle_id, std::chrono::milliseconds timeout, bool with_recorder = false,
                             const ExpectedPeers& expected = {});

}  // namespace auv

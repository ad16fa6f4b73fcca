// The plant at message level: what auv_plant publishes each tick and what it does with the rudder
// command it gets back. Shared by the DDS node and by auv_sim so that both fly identical missions.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "auv/common/mission_config.hpp"
#include "auv/common/note.hpp"
#include "auv_msgs/auv_msgs.h"
#include "plant_core.hpp"
#include "seabed_cable.hpp"

namespace auv::plant {

// What a rudder command is to the tick in hand, so that every rejection is named for its cause.
enum class CommandVerdict {
  kAccepted,         // answers this tick: applied
  kOtherVehicle,     // for another vehicle
  kPastTick,         // for a tick already flown (stale: a restarted MPC answering the old tick, a repeat)
  kFutureTick,       // for a tick not yet started (a confused or hostile writer)
  kInvalidValue,     // NaN, inf or beyond 90 deg: counted in rejected(), never applied
  kFailsafeCommand,  // the MPC's wall-clock watchdog fired: no answer, the tick waits for the real one
  kSecondWriter,     // from another writer of auv/rudder than the one commanding this vehicle
};
const char* describe(CommandVerdict v);  // for the log: "a command for a past tick (stale)"

// A rudder command as the vehicle side takes it: its verdict, and what a person should hear of it.
struct TakenCommand {
  CommandVerdict verdict = CommandVerdict::kAccepted;
  std::optional<Note> note;
  // Not the loop's own traffic (its answer, its failsafe, a repeat of the tick just answered, a
  // value it should not have sent): what a flood is made of (VehicleTicks::command_dropped).
  bool intruder = false;
};
// The notes of the one-commanding-writer rule (CommandSource), as auv_plant and auv_bridge say them.
// at: the tick in hand; writer, commanding: who they are, for a person.
Note second_writer_note(std::uint64_t at, const msg::RudderCommand& cmd, std::uint32_t vehicle_id,
                        const std::string& writer, const std::string& commanding);
Note commanding_writer_gone_note(std::uint64_t at, std::uint32_t vehicle_id);

// Who a DDS writer is, for the notes ("auv_mpc (pid 12) on host"): the node asks DDS; tests make one up.
using WriterNames = std::function<std::string(std::uint64_t writer)>;

class PlantLogic {
 public:
  // rudder_deadline_s: how long a rudder command may be held when the next is missing (QoS deadline).
  PlantLogic(const MissionConfig& mission, double rudder_deadline_s);

  std::uint64_t seq() const { return seq_; }
  // This tick's measured state and sonar contact.
  msg::VehicleState state() const;
  msg::TargetContact contact();
  // True when the command answers this tick: same vehicle and seq, finite, |delta| <= 90 deg.
  // Bad values are counted in rejected() and never applied. A failsafe command (the MPC's watchdog
  // fired on the wall clock) is not an answer: the tick waits for the real one, in lockstep as long
  // as it takes (a slow start-up can never change the trajectory), in realtime until its deadline,
  // when it flies as a missing command (held once, then neutral).
  // writer: which DDS writer the command came from (dds::writer_id); one writer commands the
  // vehicle at a time (CommandSource): another's commands are kSecondWriter while it lives.
  bool accept(const msg::RudderCommand& cmd, std::uint64_t writer = 1) {
    return verdict(cmd, writer) == CommandVerdict::kAccepted;
  }
  CommandVerdict verdict(const msg::RudderCommand& cmd, std::uint64_t writer = 1);
  // verdict(), counted by kind (counters()) and said: a second writer's, a stale one more than a
  // tick old (a repeat of the last answered tick is normal), a future one, another vehicle's, an
  // invalid value, the MPC's failsafe command (its inputs were late).
  TakenCommand take(const msg::RudderCommand& cmd, std::uint64_t writer, const WriterNames& names);
  // The commanding writer is gone (its liveliness lost, an MPC killed): released, counted and said;
  // the next writer to answer takes over. Nothing when live or none commands.
  std::optional<Note> check_commanding_writer(bool live);
  // The plant's counters on auv/counters (metrics.json processes.auv_plant), with missed: the ticks
  // flown without an answer (VehicleTicks).
  Counters counters(std::uint64_t missed) const;
  // The commanding writer is gone (liveliness lost, unmatched): the next writer to answer takes over.
  void release_writer() { source_.release(); }
  std::optional<std::uint64_t> commanding_writer() const { return source_.locked(); }
  // Applies this tick's command (nullptr: none arrived in time) over one period: seq advances.
  // Returns why the new state cannot be flown on (non-finite, or beyond anything the vehicle can
  // do: the integration diverged), empty when it is sound. The state is then not to be published.
  std::string advance(const msg::RudderCommand* cmd, std::uint64_t writer = 1);

  const VehicleSimulator& simulator() const { return sim_; }
  std::uint64_t rejected() const { return rejected_; }
  std::uint64_t failsafe_ticks() const { return failsafe_.failsafe_ticks(); }

 private:
  MissionConfig mission_;
  VehicleSimulator sim_;
  TargetModel target_;
  std::optional<CableSonar> cable_sonar_;  // kind cable only (target_ is then unused)
  MeasurementNoise noise_;
  RudderFailsafe failsafe_;
  std::uint64_t seq_ = 0;
  std::uint32_t status_ = 0;
  std::uint64_t rejected_ = 0;
  std::uint64_t stale_ = 0, future_ = 0, foreign_ = 0, mpc_failsafe_ = 0, second_writer_ = 0, writer_changes_ = 0;
  Measurement measured_{};
  CommandSource source_;
  AppliedCommand applied_;  // over the period that ended at this tick: in state()
};

}  // namespace auv::plant

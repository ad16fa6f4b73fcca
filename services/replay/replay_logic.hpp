// auv_replay at message level: the recorded vehicle side of a flight, tick by tick. It hands out
// the recorded state and contact of the tick in hand (what auv_plant published then), takes the
// live heading reference and rudder command that answer it, and when the tick closes, gives the
// replayed log row (recorded state and contact, live answers) and compares it with the recorded
// one. The tick protocol around it is auv_plant's (VehicleTicks). Open loop: the states are the
// recorded ones whatever the live MPC commands. Pure: no DDS, no clock, no I/O.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "auv/common/mission_config.hpp"
#include "auv_msgs/auv_msgs.h"
#include "mission_log.hpp"
#include "recorded_flight.hpp"
#include "replay_compare.hpp"

namespace auv::replay {

// What an answer is to the tick in hand.
enum class Taken {
  kAnswer,        // answers the tick in hand: held (a repeat replaces it: the same answer again)
  kFailsafe,      // the MPC's failsafe command (its inputs were late): no answer, as for auv_plant
  kPastTick,      // for a tick already closed (a repeat of a re-sent state's answer): dropped
  kFutureTick,    // for a tick not yet published: dropped
  kOtherVehicle,  // dropped
};

class ReplayLogic {
 public:
  ReplayLogic(const MissionConfig& mission, RecordedFlight flight);

  std::uint64_t tick() const { return tick_; }  // the tick in hand (closed: how many were replayed)
  std::uint64_t recorded_ticks() const { return flight_.ticks.size(); }
  // The recorded state and contact of the tick in hand, as the vehicle side published them.
  msg::VehicleState state() const;
  msg::TargetContact contact() const;

  Taken take(const msg::HeadingReference& ref);
  Taken take(const msg::RudderCommand& cmd);
  // Both answers of the tick in hand are in: it can close.
  bool answered() const { return ref_ && rudder_; }
  // The handshake's answer to tick 0 (VehicleTicks): tick 0 goes out afresh and is answered anew.
  void restart_tick() {
    ref_.reset();
    rudder_.reset();
  }
  // Closes the tick in hand with what it holds (what did not come is missing, NaN, as the recorder
  // logs it), compares it with the recorded row and moves to the next tick. Returns the replayed row.
  recorder::TickRecord close_tick();

  const Comparison& comparison() const { return comparison_; }
  // The replay is over: tick() ticks were replayed (fewer than recorded: the live guidance completed
  // or aborted the mission earlier, or the replay was stopped).
  void finish() { comparison_.finish(tick_, flight_.ticks.size()); }

 private:
  const recorder::TickRecord& recorded() const { return flight_.ticks.at(tick_); }
  MissionConfig mission_;
  RecordedFlight flight_;
  std::uint64_t tick_ = 0;
  std::optional<msg::HeadingReference> ref_;
  std::optional<msg::RudderCommand> rudder_;
  Comparison comparison_;
};

}  // namespace auv::replay

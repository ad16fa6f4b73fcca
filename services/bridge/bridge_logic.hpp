// auv_bridge at message level: the tick state machine between the vehicle's sentences and the DDS
// topics, with the plant's rudder failsafe and the link-silence failsafe. Time comes in as an
// argument (monotonic seconds): no clock, no I/O, no DDS, so every rule is unit-tested.
#pragma once

#include <cstdint>
#include <optional>

#include "auv_msgs/auv_msgs.h"
#include "auv/common/mission_config.hpp"
#include "plant_core.hpp"
#include "vehicle_protocol.hpp"

namespace auv::bridge {

// What the node must do after a call: publish, send, log.
struct Actions {
  std::optional<msg::VehicleState> state;      // write on auv/state
  std::optional<msg::TargetContact> contact;   // write on auv/target
  std::optional<link::DemandSentence> demand;  // send to the vehicle
  bool rudder_missed = false;    // no rudder command for the tick in time: failsafe decision sent
  bool rejected_command = false; // a rudder command of this tick was NaN, inf or beyond 90 deg
  bool stale_sentence = false;   // a sentence of an earlier tick (dropped)
  bool unexpected_sentence = false;  // a sentence the vehicle does not send (a $PAUVR): dropped
  bool link_lost = false;        // the link just went silent
  bool link_restored = false;    // the vehicle speaks again
};

struct BridgeParams {
  double sample_period_s = 0.5;
  std::uint64_t ticks = 0;
  std::uint32_t vehicle_id = 1;
  bool realtime = false;
  double rudder_deadline_s = 0.75;  // the rudder reader's QoS deadline
  double silence_timeout_s = 1.5;
  double demand_lead_s = 0.02;
  double resend_period_s = 0.25;    // lockstep: state(k) re-sent while rudder(k) is awaited, as auv_plant
};
BridgeParams bridge_params(const MissionConfig& mission, double rudder_deadline_s, double silence_timeout_s,
                           double demand_lead_s);

class BridgeLogic {
 public:
  explicit BridgeLogic(const BridgeParams& p);

  // A valid sentence from the vehicle, received at now_s.
  Actions on_sentence(const link::Sentence& s, double now_s);
  // A sample of auv/rudder.
  Actions on_rudder(const msg::RudderCommand& cmd);
  // Deadlines: the realtime rudder deadline, the lockstep re-send, the link silence.
  Actions on_time(double now_s);
  // When on_time next has something to do (monotonic seconds); +inf when nothing is pending.
  double next_event_s() const;

  bool heard_vehicle() const { return tick_.has_value(); }
  bool done() const { return done_; }  // the mission's last tick is answered
  bool link_lost() const { return link_lost_; }
  std::uint64_t tick() const { return tick_.value_or(0); }
  std::uint64_t ticks_answered() const { return answered_count_; }
  std::uint64_t failsafe_ticks() const { return failsafe_ticks_; }
  std::uint64_t missed_ticks() const { return missed_ticks_; }
  std::uint64_t rejected_commands() const { return rejected_; }
  std::uint64_t stale_sentences() const { return stale_; }
  std::uint64_t unexpected_sentences() const { return unexpected_; }
  std::uint64_t link_lost_events() const { return link_lost_events_; }

 private:
  void start_tick(const link::NavSentence& n, double now_s, Actions& a);
  void answer(const plant::RudderFailsafe::Decision& d, Actions& a);
  msg::VehicleState state_now() const;
  msg::TargetContact contact_now() const;

  BridgeParams p_;
  plant::RudderFailsafe failsafe_;
  std::optional<std::uint64_t> tick_;  // seq of the tick in hand (none before the vehicle spoke)
  link::NavSentence nav_{};
  std::optional<link::ContactSentence> contact_;        // of the tick in hand
  std::optional<link::ContactSentence> early_contact_;  // of a later tick, came before its nav
  std::optional<link::DemandSentence> demand_;          // the answer of the tick in hand, once sent
  bool bridge_failsafe_ = false;  // the last decision was the failsafe: flag in the next state
  bool link_lost_ = false;
  bool done_ = false;
  double nav_time_s_ = 0, last_heard_s_ = 0, resend_at_s_ = 0;
  std::uint64_t answered_count_ = 0, failsafe_ticks_ = 0, missed_ticks_ = 0, rejected_ = 0, stale_ = 0,
                unexpected_ = 0, link_lost_events_ = 0;
};

// Sentence <-> message, field for field (docs/vehicle-protocol.md).
msg::VehicleState to_state(const link::NavSentence& n, std::uint32_t vehicle_id, std::uint32_t extra_status);
msg::TargetContact to_contact(const link::ContactSentence& c, std::uint32_t vehicle_id);
link::NavSentence to_nav(const msg::VehicleState& s);
link::ContactSentence to_sentence(const msg::TargetContact& c);
// The demand as the command the vehicle applies: exactly the bridge's decision, so failsafe stays
// false here (the bridge already made the hold/neutral decision; the vehicle must not make it twice).
msg::RudderCommand to_command(const link::DemandSentence& d, std::uint32_t vehicle_id);

}  // namespace auv::bridge

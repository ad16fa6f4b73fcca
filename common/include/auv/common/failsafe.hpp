// Every failsafe of the loop in one place: what causes it, who detects it, what it does, which one
// wins when several hold at once, and what clears it. The actions themselves run where the fault
// is seen (the plant's and bridge's rudder failsafe, the MPC's, the bridge's link, guidance's
// watches, the stall and start-up rules of VehicleTicks); this table is the one description of
// them, and docs/failsafes.md is made from it (tests/unit/failsafe_test.cpp keeps the two equal).
// The deadline every one of them counts from follows from the mission's sample period here.
#pragma once

#include <array>
#include <string>

namespace auv::failsafe {

// How long a tick's input may be missing before a failsafe acts: 1.5 sample periods (750 ms at
// 2 Hz). The DDS deadline of the state and rudder topics is set from it (setup_node), auv_sim and
// the vehicle emulator use it directly, and the rudder is held over the periods it covers (one).
constexpr double kDeadlinePeriods = 1.5;
inline double deadline_s(double sample_period_s) { return kDeadlinePeriods * sample_period_s; }

struct Rule {
  int precedence;       // 1 wins over 2 and so on: the action of the lowest number holds
  const char* code;     // its auv/event code
  const char* detects;  // the process that sees it
  const char* cause;
  const char* action;
  const char* clears;
};

// In order of precedence.
inline const std::array<Rule, 13>& rules() {
  static const std::array<Rule, 13> r{{
      {1, "non_finite_state", "auv_plant", "the simulated state is not finite or beyond anything the vehicle can do",
       "the mission ends (aborted, exit 4); the state is not published", "nothing: the flight is over"},
      {1, "startup", "auv_plant, auv_bridge",
       "the loop does not close on tick 0 (or the vehicle does not speak) within --startup-timeout",
       "the mission ends (aborted, exit 4)", "nothing: the flight never started"},
      {1, "stall", "auv_plant, auv_bridge",
       "lockstep: a tick waits mission.stall_timeout_s for its command; realtime: no valid command for that long",
       "the mission ends (aborted, exit 4)", "nothing: the flight is over"},
      {1, "echo_lost", "auv_guidance", "no valid sonar echo for guidance.echo_lost_abort_s",
       "the mission ends (aborted, exit 4); that tick is not answered", "nothing: the flight is over"},
      {1, "waypoint_unreachable", "auv_guidance",
       "the current keeps the leg unreachable for guidance.current.unreachable_abort_s",
       "the mission ends (aborted, exit 4); that tick is not answered", "nothing: the flight is over"},
      {1, "joined_mid_flight", "auv_guidance", "a restarted guidance joins a waypoint mission past tick 0",
       "the mission ends (aborted, exit 4): the waypoints reached died with the process",
       "nothing: the flight is over"},
      {2, "link_lost", "auv_bridge", "no valid sentence from the vehicle for link.silence_timeout_s",
       "auv/state flagged STATUS_FAILSAFE_RUDDER | STATUS_LINK_LOST; the tick's demand neutral",
       "the next valid sentence (link_restored)"},
      {3, "missed", "auv_plant, auv_bridge, the vehicle",
       "no valid rudder command for a tick by its deadline (realtime; lockstep waits)",
       "the last command is held for the periods the deadline covers (one), then the rudder goes neutral and "
       "auv/state carries STATUS_FAILSAFE_RUDDER",
       "the next command accepted for its tick"},
      {4, "vehicle_missing", "auv_mpc, auv_guidance", "no auv/state at all for the deadline, mid-mission",
       "said once per gap; the MPC commands neutral (its failsafe command) for the tick due, once per deadline",
       "the next state sample"},
      {5, "failsafe", "auv_mpc", "a tick's state came but its heading reference not, within the deadline",
       "a neutral command flagged failsafe; the vehicle side takes it as no answer and waits on for the real "
       "one (realtime: until the tick's deadline, then missed applies)",
       "the tick's reference (its real answer)"},
      {6, "implausible", "auv_bridge", "a vehicle state not reachable from the last one taken (link.plausibility)",
       "published once flagged STATUS_IMPLAUSIBLE, not taken as the tick's state; guidance and the MPC reject it",
       "the next plausible state"},
      {6, "echo_lost (warning)", "auv_guidance", "no valid sonar echo for guidance.echo_lost_warn_s",
       "said once per loss; guidance holds the heading", "the next valid echo"},
      {6, "waypoint_unreachable (warning)", "auv_guidance", "the current makes the leg to the waypoint unreachable",
       "said once per episode; guidance holds the heading into the current", "the leg made good again"},
  }};
  return r;
}

// docs/failsafes.md's table, made from rules().
inline std::string markdown_table() {
  std::string t = "| precedence | code | detected by | cause | action | cleared by |\n|---|---|---|---|---|---|\n";
  for (const Rule& r : rules())
    t += "| " + std::to_string(r.precedence) + " | `" + r.code + "` | " + r.detects + " | " + r.cause + " | " +
         r.action + " | " + r.clears + " |\n";
  return t;
}

}  // namespace auv::failsafe

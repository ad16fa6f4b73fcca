// The tick protocol of a vehicle side, as one pure state machine: auv_plant flies it, the vehicle
// emulator behind auv_bridge paces its vehicle with it, auv_bridge takes its waiting rules
// (AnswerWait), and auv_sim drives the same object, so the distributed flight and the in-process
// one follow the same rules. Time comes in as an argument (monotonic seconds): no clock, no I/O, no
// DDS, and every rule is unit-tested (tests/unit/vehicle_ticks_test.cpp).
//
// The protocol, for tick k:
//   handshake  tick 0 goes out before the mission clock starts and is re-sent every resend period
//              until it is answered (every path of the loop is then open) or the start-up timeout
//              ends the mission. The plant then starts tick 0 afresh on the mission clock (a
//              repeated tick is answered the same); the emulator flies the handshake's answer.
//   publish    the tick's state goes out (realtime: when its time k*T on the mission clock comes;
//              a whole period or more late, the schedule slides to now: no burst, periods counted).
//   wait       for the tick's answer. lockstep: as long as it takes up to the stall timeout, the
//              state re-sent every resend period, each report period a line saying what waits.
//              realtime: until margin before the next tick is due; then the tick flies without an
//              answer (missed), and with no answer at all for the stall timeout the mission ends.
//   fly        the tick's command over one period; the flight is done after the last tick, or
//              after the tick guidance marked the mission complete.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "auv/common/mission_config.hpp"
#include "auv/common/note.hpp"

namespace auv::plant {

constexpr double kForever = std::numeric_limits<double>::infinity();

struct TickRules {
  bool realtime = false;
  double period_s = 0.5;
  std::uint64_t ticks = 0;
  double stall_timeout_s = kForever;    // lockstep: the longest a tick waits; realtime: the longest with no answer
  double startup_timeout_s = kForever;  // the handshake must close within this
  double resend_period_s = 0.25;        // lockstep and the handshake: unanswered state re-sent this often
  double report_period_s = 1.0;         // lockstep: a waiting tick is said this often (kForever: never)
  double margin_s = 0.002;              // realtime: an answer must be in this long before the next tick
  bool fly_handshake_answer = false;    // the emulator: tick 0's answer in the handshake is flown
};
// The rules of auv_plant (and auv_sim) for a mission.
TickRules plant_tick_rules(const MissionConfig& mission, double startup_timeout_s);
// The rules of a vehicle behind auv_bridge (the emulator): the handshake's answer flies, and no
// stall, start-up limit or report of its own (the bridge has them).
TickRules vehicle_tick_rules(const MissionConfig& mission);

// One tick waiting for its answer in lockstep: when to re-send, when to say it waits, when it has
// stalled. auv_plant and the emulator through VehicleTicks; auv_bridge directly (its ticks are the
// vehicle's, but a lockstep tick waits on the MPC as the plant's does).
class AnswerWait {
 public:
  AnswerWait(double resend_period_s, double report_period_s, double stall_timeout_s)
      : resend_period_s_(resend_period_s), report_period_s_(report_period_s), stall_timeout_s_(stall_timeout_s) {}
  void begin(double now_s);
  void end() { waiting_ = false; }
  bool waiting() const { return waiting_; }
  double since_s() const { return since_s_; }
  // What is due at now_s (each at most once per period).
  bool resend_due(double now_s);
  bool report_due(double now_s);
  bool stalled(double now_s) const { return waiting_ && now_s - since_s_ >= stall_timeout_s_; }
  double next_event_s() const;

 private:
  double resend_period_s_, report_period_s_, stall_timeout_s_;
  bool waiting_ = false;
  double since_s_ = 0, resend_at_s_ = 0, report_at_s_ = 0;
};

// What a lockstep tick waiting for its answer says: each report period, and when it has stalled
// (which ends the mission). links: the loop's endpoints, for the reader of the log.
Note waiting_note(std::uint64_t tick, double waited_s, const std::string& links);
Note stall_note(std::uint64_t tick, double stall_timeout_s, const std::string& links);

// What the node does after a call, in this order: fly, then publish, then say the note.
struct TickActions {
  bool fly = false;          // fly the tick just closed over one period: with the answer taken
  bool fly_missing = false;  // ... without one (realtime: its deadline passed)
  bool publish = false;      // publish the tick in hand's state and contact
  bool resend = false;       // ... a re-send of it (same samples: lockstep, the handshake)
  Notes notes;               // waiting, missed, and why the mission ends (an abort, last)
  bool done = false;         // the flight is over: nothing more is flown or published
};

class VehicleTicks {
 public:
  enum class Phase { kHandshake, kWaiting, kPaced, kDone, kAborted };
  // links: for the reports, what the loop's endpoints look like ("auv/state readers: ..."), "" if none.
  explicit VehicleTicks(const TickRules& rules, std::function<std::string()> links = {});

  // The flight begins: tick 0 goes out (the handshake).
  TickActions start(double now_s);
  // The node took an answer to the tick in hand (the plant's verdict: accepted).
  TickActions answered(double now_s);
  // Time passes: re-sends, reports, the realtime deadline, the stall, a paced tick due.
  TickActions on_time(double now_s);
  // Guidance marked the mission complete at tick seq: the flight ends once that tick is flown.
  void complete_at(std::uint64_t seq);
  std::optional<std::uint64_t> completed_at() const { return complete_at_; }
  // The MPC sent its failsafe command for tick seq (its inputs were late): no answer, but a tick
  // that then flies missing says so.
  void failsafe_offered(std::uint64_t seq) { failsafe_offered_ = seq; }
  // The node dropped n commands it does not take (from a writer not admitted or not commanding,
  // for another vehicle or tick): a tick that then flies missing says how many came while it
  // waited, and is counted as lost to a flood (warning "flood"): what a flood cost, not only its size.
  void command_dropped(std::uint64_t n = 1) { dropped_in_tick_ += n; }
  std::uint64_t flooded_ticks() const { return flooded_; }

  // When on_time next has something to do; kForever when nothing is pending.
  double next_event_s() const;
  Phase phase() const { return phase_; }
  bool done() const { return phase_ == Phase::kDone || phase_ == Phase::kAborted; }
  bool awaiting_answer() const { return phase_ == Phase::kHandshake || phase_ == Phase::kWaiting; }
  std::uint64_t tick() const { return tick_; }  // the tick in hand (flown: how many ticks flew)
  std::uint64_t missed() const { return missed_; }
  double max_lateness_s() const { return max_lateness_s_; }  // realtime: latest publication after its time
  // realtime: whole periods the schedule slid because the process fell behind (stopped, starved).
  std::uint64_t periods_skipped() const { return periods_skipped_; }
  std::optional<double> mission_start_s() const { return mission_start_s_; }

 private:
  TickActions publish(double now_s);
  TickActions fly(double now_s, bool with_answer);
  TickActions abort(Note why);
  double due_s(std::uint64_t k) const { return *mission_start_s_ + static_cast<double>(k) * rules_.period_s; }
  std::string links_text() const;

  TickRules rules_;
  std::function<std::string()> links_;
  Phase phase_ = Phase::kHandshake;
  std::uint64_t tick_ = 0;
  std::optional<std::uint64_t> complete_at_;
  std::optional<std::uint64_t> failsafe_offered_;
  std::optional<double> mission_start_s_;
  double handshake_until_s_ = kForever;
  double last_answer_s_ = 0;
  AnswerWait wait_;
  std::uint64_t missed_ = 0;
  std::uint64_t dropped_in_tick_ = 0;  // commands dropped since the tick before closed
  std::uint64_t flooded_ = 0;          // missed ticks with commands dropped meanwhile
  double max_lateness_s_ = 0;
  std::uint64_t periods_skipped_ = 0;
};

}  // namespace auv::plant

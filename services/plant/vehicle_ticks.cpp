#include "vehicle_ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace auv::plant {

TickRules plant_tick_rules(const MissionConfig& mission, double startup_timeout_s) {
  TickRules r;
  r.realtime = mission.clock == ClockMode::kRealtime;
  r.period_s = mission.sample_period_s;
  r.ticks = mission.ticks;
  r.stall_timeout_s = mission.stall_timeout_s;
  r.startup_timeout_s = startup_timeout_s;
  return r;
}

TickRules vehicle_tick_rules(const MissionConfig& mission) {
  TickRules r = plant_tick_rules(mission, kForever);
  r.stall_timeout_s = kForever;
  r.report_period_s = kForever;
  r.fly_handshake_answer = true;
  return r;
}

void AnswerWait::begin(double now_s) {
  waiting_ = true;
  since_s_ = now_s;
  resend_at_s_ = now_s + resend_period_s_;
  report_at_s_ = now_s + report_period_s_;
}

bool AnswerWait::resend_due(double now_s) {
  if (!waiting_ || now_s < resend_at_s_) return false;
  resend_at_s_ = now_s + resend_period_s_;
  return true;
}

bool AnswerWait::report_due(double now_s) {
  if (!waiting_ || now_s < report_at_s_) return false;
  report_at_s_ = now_s + report_period_s_;
  return true;
}

double AnswerWait::next_event_s() const {
  if (!waiting_) return kForever;
  return std::min({resend_at_s_, report_at_s_, since_s_ + stall_timeout_s_});
}

VehicleTicks::VehicleTicks(const TickRules& rules, std::function<std::string()> links)
    : rules_(rules),
      links_(std::move(links)),
      wait_(rules.resend_period_s, rules.report_period_s, rules.stall_timeout_s) {}

std::string VehicleTicks::links_text() const { return links_ ? links_() : std::string(); }

namespace {
std::string seconds(double s) { return std::to_string(static_cast<long long>(s)); }
}  // namespace

Note waiting_note(std::uint64_t tick, double waited_s, const std::string& links) {
  return warning_note(tick, "waiting",
                      "tick " + std::to_string(tick) + ": no auv/rudder for it for " + seconds(waited_s) +
                          " s (lockstep waits); " + links);
}

Note stall_note(std::uint64_t tick, double stall_timeout_s, const std::string& links) {
  return abort_note(tick, "stall",
                    "stall: no auv/rudder for tick " + std::to_string(tick) +
                        " within mission.stall_timeout_s = " + seconds(stall_timeout_s) + " s (lockstep): " + links);
}

TickActions VehicleTicks::start(double now_s) {
  phase_ = Phase::kHandshake;
  handshake_until_s_ = now_s + rules_.startup_timeout_s;
  wait_.begin(now_s);
  TickActions a;
  a.publish = true;
  return a;
}

TickActions VehicleTicks::publish(double now_s) {
  phase_ = Phase::kWaiting;
  wait_.begin(now_s);
  TickActions a;
  a.publish = true;
  if (!rules_.realtime) return a;
  const double late_s = now_s - due_s(tick_);
  max_lateness_s_ = std::max(max_lateness_s_, late_s);
  if (late_s >= rules_.period_s) {
    // Fallen behind (the process was stopped or starved): flying the ticks due meanwhile at once
    // would be a burst no vehicle flies. The schedule slides to now instead (this tick goes out now,
    // the next one a period later); the whole periods missed are counted.
    const auto skipped = static_cast<std::uint64_t>(std::floor(late_s / rules_.period_s));
    *mission_start_s_ += late_s;
    periods_skipped_ += skipped;
    char text[200];
    std::snprintf(text, sizeof text,
                  "tick %llu went out %.1f s behind the mission clock (the process was stopped or starved): "
                  "%llu periods skipped, the schedule slid; no burst of ticks",
                  static_cast<unsigned long long>(tick_), late_s, static_cast<unsigned long long>(skipped));
    a.notes.push_back(warning_note(tick_, "behind", text));
  }
  return a;
}

TickActions VehicleTicks::abort(Note why) {
  phase_ = Phase::kAborted;
  wait_.end();
  TickActions a;
  a.notes.push_back(std::move(why));
  a.done = true;
  return a;
}

TickActions VehicleTicks::fly(double now_s, bool with_answer) {
  const std::uint64_t flown = tick_++;
  dropped_in_tick_ = 0;  // the next tick's count starts as this one closes
  wait_.end();
  if (with_answer) last_answer_s_ = now_s;
  TickActions a;
  if (tick_ >= rules_.ticks || (complete_at_ && *complete_at_ <= flown)) {
    phase_ = Phase::kDone;
    a.done = true;
  } else if (!rules_.realtime || now_s >= due_s(tick_)) {
    a = publish(now_s);  // lockstep: the next tick at once; realtime: it is already due (an overrun)
  } else {
    phase_ = Phase::kPaced;
  }
  (with_answer ? a.fly : a.fly_missing) = true;
  return a;
}

TickActions VehicleTicks::answered(double now_s) {
  if (phase_ == Phase::kHandshake) {
    // The loop has closed on tick 0: every path is open, the mission clock starts now.
    last_answer_s_ = now_s;
    mission_start_s_ = now_s;
    if (rules_.fly_handshake_answer) return fly(now_s, true);
    return publish(now_s);  // tick 0 afresh, on the mission clock
  }
  if (phase_ != Phase::kWaiting) return {};
  return fly(now_s, true);
}

TickActions VehicleTicks::on_time(double now_s) {
  TickActions a;
  switch (phase_) {
    case Phase::kHandshake:
      if (now_s >= handshake_until_s_)
        return abort(abort_note(0, "startup",
                                "start-up: the loop did not close: no auv/rudder for tick 0 within " +
                                    seconds(rules_.startup_timeout_s) +
                                    " s (is auv/state reaching the MPC, and its "
                                    "commands coming back?): " +
                                    links_text()));
      a.resend = a.publish = wait_.resend_due(now_s);
      return a;
    case Phase::kWaiting:
      if (rules_.realtime) {
        if (now_s < due_s(tick_ + 1) - rules_.margin_s) return a;
        ++missed_;
        Note missed = warning_note(tick_, "missed",
                                   "no rudder command for tick " + std::to_string(tick_) + " in time" +
                                       (failsafe_offered_ == tick_ ? " (only the MPC's failsafe command)" : ""));
        const std::uint64_t dropped = dropped_in_tick_;  // before fly() starts the next tick's count
        if (now_s - last_answer_s_ > rules_.stall_timeout_s)
          a = abort(abort_note(tick_, "stall",
                               "stall: no valid rudder command for " + seconds(rules_.stall_timeout_s) +
                                   " s (mission.stall_timeout_s, realtime, rudder neutral): " + links_text()));
        else a = fly(now_s, false);
        if (dropped > 0) {
          // Whatever the dropped commands cost (the readers' and the node's time), this tick is
          // what it cost the flight: said here, and in the outcome's reason (the recorder).
          ++flooded_;
          a.notes.insert(a.notes.begin(),
                         warning_note(missed.seq, "flood",
                                      "tick " + std::to_string(missed.seq) + " had no command in time while " +
                                          std::to_string(dropped) +
                                          " commands the vehicle does not take arrived (other writers, ticks or "
                                          "vehicles): a flood cost this tick"));
        }
        a.notes.insert(a.notes.begin(), std::move(missed));
        return a;
      }
      if (wait_.stalled(now_s)) return abort(stall_note(tick_, rules_.stall_timeout_s, links_text()));
      a.resend = a.publish = wait_.resend_due(now_s);
      if (wait_.report_due(now_s)) a.notes.push_back(waiting_note(tick_, now_s - wait_.since_s(), links_text()));
      return a;
    case Phase::kPaced:
      if (now_s < due_s(tick_)) return a;
      return publish(now_s);
    case Phase::kDone:
    case Phase::kAborted:
      return a;
  }
  return a;
}

void VehicleTicks::complete_at(std::uint64_t seq) {
  if (!complete_at_ || seq < *complete_at_) complete_at_ = seq;
  // A paced tick not yet published after the complete one: the flight is over now.
  if (phase_ == Phase::kPaced && *complete_at_ < tick_) phase_ = Phase::kDone;
}

double VehicleTicks::next_event_s() const {
  switch (phase_) {
    case Phase::kHandshake:
      return std::min(handshake_until_s_, wait_.next_event_s());
    case Phase::kWaiting:
      return rules_.realtime ? due_s(tick_ + 1) - rules_.margin_s : wait_.next_event_s();
    case Phase::kPaced:
      return due_s(tick_);
    default:
      return kForever;
  }
}

}  // namespace auv::plant

#include "guidance_logic.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "auv/common/angles.hpp"

namespace auv::guidance {

EchoLostWatch::EchoLostWatch(double warn_s, double abort_s, double period_s)
    : period_s_(period_s),
      warn_after_ticks_(static_cast<std::uint64_t>(std::floor(warn_s / period_s + 1e-9))),
      abort_after_ticks_(static_cast<std::uint64_t>(std::floor(abort_s / period_s + 1e-9))) {}

Verdict EchoLostWatch::update(std::uint64_t seq, const msg::TargetContact& c, double vehicle_x, double vehicle_y) {
  Verdict v;
  v.code = "echo_lost";
  if (!seen_any_tick_) {
    seen_any_tick_ = true;
    first_seq_ = seq;
  }
  if (c.valid()) {
    seen_echo_ = true;
    last_echo_seq_ = seq;
    last_echo_x_ = c.x();
    last_echo_y_ = c.y();
    warned_ = false;  // the next loss is warned of again
    return v;
  }
  if (aborted_) return v;
  // Ticks without an echo: since the last echo, or (never one) counting the first tick seen.
  const std::uint64_t lost = seen_echo_ ? seq - last_echo_seq_ : seq - first_seq_ + 1;
  if (lost > abort_after_ticks_) {
    aborted_ = true;
    v.kind = Verdict::Kind::kAbort;
    v.text = describe(seq, lost, vehicle_x, vehicle_y) +
             ": the cable is out of the sonar's sight (out of range, or "
             "past its end); the mission cannot go on";
  } else if (lost > warn_after_ticks_ && !warned_) {
    warned_ = true;
    v.kind = Verdict::Kind::kWarning;
    v.text = describe(seq, lost, vehicle_x, vehicle_y) + ": holding the heading";
  }
  return v;
}

std::string EchoLostWatch::describe(std::uint64_t seq, std::uint64_t lost, double vehicle_x, double vehicle_y) const {
  char text[300];
  const double lost_s = static_cast<double>(lost) * period_s_;
  if (seen_echo_)
    std::snprintf(text, sizeof text,
                  "no valid sonar echo for %.1f s (since tick %llu, the last echo at (%.1f, %.1f) m); the vehicle at "
                  "(%.1f, %.1f) m at tick %llu",
                  lost_s, static_cast<unsigned long long>(last_echo_seq_), last_echo_x_, last_echo_y_, vehicle_x,
                  vehicle_y, static_cast<unsigned long long>(seq));
  else
    std::snprintf(text, sizeof text,
                  "no valid sonar echo for %.1f s (none since tick %llu, the first seen); the vehicle at (%.1f, %.1f) "
                  "m at tick %llu",
                  lost_s, static_cast<unsigned long long>(first_seq_), vehicle_x, vehicle_y,
                  static_cast<unsigned long long>(seq));
  return text;
}

UnreachableLegWatch::UnreachableLegWatch(double abort_s, double period_s, double speed_through_water_mps)
    : period_s_(period_s),
      speed_(speed_through_water_mps),
      abort_after_ticks_(static_cast<std::uint64_t>(std::floor(abort_s / period_s + 1e-9))) {}

Verdict UnreachableLegWatch::update(std::uint64_t seq, const GuidanceOutput& out, const Waypoint& target,
                                    double vehicle_x, double vehicle_y) {
  Verdict v;
  v.code = "waypoint_unreachable";
  if (aborted_) return v;
  if (!out.leg_unreachable) {
    in_episode_ = false;
    return v;
  }
  if (!in_episode_) {
    in_episode_ = true;
    since_ = seq;
    v.kind = Verdict::Kind::kWarning;
    v.text = describe(out, target, vehicle_x, vehicle_y, seq) + ": holding the heading into the current";
  } else if (seq - since_ > abort_after_ticks_) {
    aborted_ = true;
    v.kind = Verdict::Kind::kAbort;
    char held[80];
    std::snprintf(held, sizeof held, " for %.1f s (since tick %llu)", static_cast<double>(seq - since_) * period_s_,
                  static_cast<unsigned long long>(since_));
    v.text = describe(out, target, vehicle_x, vehicle_y, seq) + held + ": the mission cannot go on";
  }
  return v;
}

std::string UnreachableLegWatch::describe(const GuidanceOutput& out, const Waypoint& target, double vehicle_x,
                                          double vehicle_y, std::uint64_t seq) const {
  const double speed = std::hypot(out.current_north, out.current_east);
  // Clockwise from north in [0, 360) as printed: 359.7 is "0".
  const double towards = std::fmod(std::round(rad2deg(std::atan2(out.current_east, out.current_north))) + 360.0, 360.0);
  char why[200];
  if (std::abs(out.current_cross) >= speed_)
    std::snprintf(why, sizeof why, "%.2f m/s across the leg, at or above the vehicle's %.2f m/s through the water",
                  std::abs(out.current_cross), speed_);
  else
    std::snprintf(
        why, sizeof why,
        "%.2f m/s across the leg: at the vehicle's %.2f m/s through the water it makes good %.2f m/s along it",
        std::abs(out.current_cross), speed_, out.speed_made_good);
  char text[500];
  std::snprintf(text, sizeof text,
                "waypoint %d at (%.1f, %.1f) m unreachable: the current, estimated %.2f m/s towards %.0f deg, has %s; "
                "the vehicle at (%.1f, %.1f) m at tick %llu",
                out.waypoint_index, target.x_m, target.y_m, speed, towards, why, vehicle_x, vehicle_y,
                static_cast<unsigned long long>(seq));
  return text;
}

GuidanceLogic::GuidanceLogic(const MissionConfig& mission)
    : mission_(mission),
      core_(mission.guidance, mission.ticks, mission.sample_period_s),
      echo_watch_(mission.guidance.echo_lost_warn_s, mission.guidance.echo_lost_abort_s, mission.sample_period_s),
      leg_watch_(mission.guidance.current.unreachable_abort_s, mission.sample_period_s,
                 mission.guidance.speed_through_water_mps) {}

std::string GuidanceLogic::why_rejected(const msg::VehicleState& s) {
  std::string why;
  if (s.vehicle_id() != mission_.vehicle_id) why = "for vehicle " + std::to_string(s.vehicle_id()) + ", not this one";
  else if (s.status() & msg::STATUS_IMPLAUSIBLE)
    why = "flagged implausible by the vehicle side (not the vehicle's state)";
  else if (!std::isfinite(s.x()) || !std::isfinite(s.y()) || !std::isfinite(s.psi())) why = "x, y or psi is NaN or inf";
  if (!why.empty()) ++rejected_;
  return why;
}

std::string GuidanceLogic::why_rejected(const msg::TargetContact& c) {
  std::string why;
  if (c.vehicle_id() != mission_.vehicle_id) why = "for vehicle " + std::to_string(c.vehicle_id()) + ", not this one";
  else if (!std::isfinite(c.x()) || !std::isfinite(c.y())) why = "x or y is NaN or inf";
  if (!why.empty()) ++rejected_;
  return why;
}

msg::HeadingReference GuidanceLogic::step(const msg::VehicleState& s, const msg::TargetContact* c) {
  GuidanceInput in;
  in.seq = s.seq();
  in.x = s.x();
  in.y = s.y();
  in.psi = s.psi();
  in.u = s.u();
  in.v = s.v();
  if (c) {
    in.target_valid = c->valid();
    in.target_x = c->x();
    in.target_y = c->y();
  }
  verdict_ = c ? echo_watch_.update(s.seq(), *c, s.x(), s.y()) : Verdict{};
  const GuidanceOutput out = core_.step(in);
  if (verdict_.kind == Verdict::Kind::kNone && out.waypoint_index >= 0 && !out.mission_complete)
    verdict_ = leg_watch_.update(s.seq(), out, mission_.guidance.waypoints[out.waypoint_index], s.x(), s.y());
  msg::HeadingReference ref;
  ref.vehicle_id(mission_.vehicle_id);
  ref.seq(s.seq());
  ref.stamp(s.stamp());
  ref.psi_ref(out.psi_ref);
  ref.mode(static_cast<std::uint32_t>(out.mode));
  ref.los_angle(out.los_angle);
  ref.waypoint_index(out.waypoint_index);
  ref.waypoints_reached(static_cast<std::uint32_t>(out.waypoints_reached));
  ref.cross_track_error(out.cross_track);
  ref.mission_complete(out.mission_complete);
  ref.psi_ref_preview(out.preview);
  return ref;
}

GuidanceAnswering::GuidanceAnswering(const MissionConfig& mission, double deadline_s, double now_s)
    : mission_(mission), logic_(mission), deadline_s_(deadline_s), last_state_s_(now_s) {}

void GuidanceAnswering::take_state(const msg::VehicleState& s, double now_s, Notes& notes) {
  if (ended_) return;
  if (const std::string why = logic_.why_rejected(s); !why.empty()) {
    notes.push_back(rejected_note(s.seq(), "rejected_state", "a state sample", why));
    return;
  }
  last_state_s_ = now_s;
  if (went_back_.check(s.seq(), answered_ ? std::optional<std::uint64_t>(answered_->seq()) : std::nullopt, notes))
    return;
  if (!state_ && s.seq() > 0) {
    if (mission_.guidance.law == GuidanceLaw::kWaypoints) {
      end_ = abort_note(s.seq(), "joined_mid_flight",
                        "auv_guidance joined vehicle " + std::to_string(mission_.vehicle_id) +
                            "'s waypoint mission at tick " + std::to_string(s.seq()) +
                            " with no record of the waypoints already reached: it cannot steer "
                            "it on honestly");
      ended_ = true;
      return;
    }
    // A seabed cable's line estimate is history too, but one the echoes rebuild within a baseline
    // of travel (the heading held meanwhile, 20 s at most, once the bias is due).
    const bool cable = mission_.plant.target.kind == TargetKind::kCable;
    notes.push_back(warning_note(
        s.seq(), "joined_mid_flight",
        "joined the flight at tick " + std::to_string(s.seq()) +
            (cable                                        ? ": the cable's line estimate starts afresh from the echoes"
             : mission_.guidance.law == GuidanceLaw::kPng ? ": the PNG reference starts again on the line of sight"
                                                          : ": pure pursuit needs no history")));
  }
  state_ = s;
  fresh_state_ = true;
  vehicle_missing_ = false;
}

void GuidanceAnswering::take_contact(const msg::TargetContact& c, Notes& notes) {
  if (ended_) return;
  if (const std::string why = logic_.why_rejected(c); !why.empty()) {
    notes.push_back(rejected_note(c.seq(), "rejected_target", "a target sample", why));
    return;
  }
  contact_ = c;
}

double GuidanceAnswering::next_event_s() const {
  if (end_) return 0;  // said by the next answer(), now
  if (ended_ || !state_ || vehicle_missing_ || state_->seq() + 1 >= mission_.ticks)
    return std::numeric_limits<double>::infinity();
  return last_state_s_ + deadline_s_ + 1e-3;  // just past it: answer() acts when more than a deadline passed
}

GuidanceStep GuidanceAnswering::answer(double now_s) {
  GuidanceStep out;
  out.seq = tick();
  const bool fresh = fresh_state_;
  fresh_state_ = false;
  if (end_) {  // said once, by the step after it was found
    out.notes.push_back(*end_);
    out.abort = true;
    end_.reset();
    return out;
  }
  if (ended_ || !state_) return out;
  // No state at all (not even the lockstep re-sends) for a deadline, mid-mission: the vehicle side
  // is gone. Said once per gap and counted.
  if (!vehicle_missing_ && state_->seq() + 1 < mission_.ticks && now_s - last_state_s_ > deadline_s_) {
    vehicle_missing_ = true;
    ++vehicle_missing_events_;
    out.notes.push_back(warning_note(state_->seq(), "vehicle_missing",
                                     "no auv/state for " + std::to_string(static_cast<int>(1000 * deadline_s_)) +
                                         " ms after tick " + std::to_string(state_->seq()) +
                                         ": the vehicle side (auv_plant or auv_bridge) is missing"));
    out.due = CountersDue::kNow;  // the mission may be ending: the counters now
  }
  if (answered_ && answered_->seq() == state_->seq()) {
    if (fresh) out.ref = *answered_;  // the vehicle side asks again: the same answer
    return out;
  }
  const bool need_contact = logic_.needs_contact();
  if (need_contact && (!contact_ || contact_->seq() != state_->seq())) return out;
  const msg::HeadingReference ref = logic_.step(*state_, need_contact ? &*contact_ : nullptr);
  const Verdict& verdict = logic_.verdict();
  if (verdict.kind == Verdict::Kind::kAbort) {
    // The sonar has lost the cable for good, or the current the waypoint: this tick is not
    // answered and the mission ends.
    out.notes.push_back(abort_note(state_->seq(), verdict.code, verdict.text));
    out.abort = ended_ = true;
    return out;
  }
  if (verdict.kind == Verdict::Kind::kWarning)
    out.notes.push_back(warning_note(state_->seq(), verdict.code, verdict.text));
  answered_ = ref;
  out.ref = ref;
  out.seq = ref.seq();
  if (ref.mission_complete()) out.due = CountersDue::kFinal;
  return out;
}

Counters GuidanceAnswering::counters() const {
  return {{"ticks_answered", answered_ ? answered_->seq() + 1 : 0},
          {"rejected_samples", logic_.rejected()},
          {"vehicle_missing_events", vehicle_missing_events_},
          {"states_gone_back", went_back_.count()}};
}

std::string GuidanceAnswering::summary() const {
  return "stopped after tick " + (answered_ ? std::to_string(answered_->seq()) : std::string("none")) + ", " +
         std::to_string(logic_.rejected()) + " rejected samples";
}

}  // namespace auv::guidance

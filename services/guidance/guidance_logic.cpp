#include "guidance_logic.hpp"

#include <cmath>
#include <cstdio>

namespace auv::guidance {

EchoLostWatch::EchoLostWatch(double warn_s, double abort_s, double period_s)
    : period_s_(period_s),
      warn_after_ticks_(static_cast<std::uint64_t>(std::floor(warn_s / period_s + 1e-9))),
      abort_after_ticks_(static_cast<std::uint64_t>(std::floor(abort_s / period_s + 1e-9))) {}

EchoVerdict EchoLostWatch::update(std::uint64_t seq, const msg::TargetContact& c, double vehicle_x, double vehicle_y) {
  EchoVerdict v;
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
    v.kind = EchoVerdict::Kind::kAbort;
    v.text = describe(seq, lost, vehicle_x, vehicle_y) + ": the cable is out of the sonar's sight (out of range, or "
                                                         "past its end); the mission cannot go on";
  } else if (lost > warn_after_ticks_ && !warned_) {
    warned_ = true;
    v.kind = EchoVerdict::Kind::kWarning;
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

GuidanceLogic::GuidanceLogic(const MissionConfig& mission)
    : mission_(mission),
      core_(mission.guidance, mission.ticks, mission.sample_period_s),
      echo_watch_(mission.guidance.echo_lost_warn_s, mission.guidance.echo_lost_abort_s, mission.sample_period_s) {}

std::string GuidanceLogic::why_rejected(const msg::VehicleState& s) {
  std::string why;
  if (s.vehicle_id() != mission_.vehicle_id) why = "for vehicle " + std::to_string(s.vehicle_id()) + ", not this one";
  else if (s.status() & msg::STATUS_IMPLAUSIBLE) why = "flagged implausible by the vehicle side (not the vehicle's state)";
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
  if (c) {
    in.target_valid = c->valid();
    in.target_x = c->x();
    in.target_y = c->y();
  }
  echo_ = c ? echo_watch_.update(s.seq(), *c, s.x(), s.y()) : EchoVerdict{};
  const GuidanceOutput out = core_.step(in);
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
  return ref;
}

}  // namespace auv::guidance

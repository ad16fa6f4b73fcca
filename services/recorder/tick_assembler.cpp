#include "tick_assembler.hpp"

#include <cmath>
#include <cstdio>

#include "auv/common/angles.hpp"

namespace auv::recorder {

AssemblerParams assembler_params(const MissionConfig& mission, double startup_timeout_s) {
  AssemblerParams p;
  p.vehicle_id = mission.vehicle_id;
  p.sample_period_s = mission.sample_period_s;
  p.stall_timeout_s = mission.stall_timeout_s;
  p.startup_timeout_s = startup_timeout_s;
  // Generous bounds: twice the vehicle's speed through the water plus the current, and 60 deg/s of
  // turn (the NPS AUV turns at about 6 deg/s at full rudder). Beyond them no vehicle of the mission
  // moves: the state was spliced from another flight, or is corrupt.
  p.max_speed_mps = 2.0 * mission.vehicle.speed_mps + mission.plant.current.speed_mps + 1.0;
  p.max_turn_rate_radps = deg2rad(60.0);
  return p;
}

TickAssembler::TickAssembler(const AssemblerParams& p) : p_(p) {}

void TickAssembler::fail(const std::string& why) {
  if (failure_.empty()) failure_ = why;
}

TickAssembler::Pending* TickAssembler::slot(std::uint64_t seq) {
  if (next_ && seq < *next_) return nullptr;  // already written (a re-sent sample)
  return &pending_[seq];
}

void TickAssembler::on_state(const msg::VehicleState& s, std::uint64_t writer, double now_s, std::int64_t now_ns) {
  if (s.vehicle_id() != p_.vehicle_id) {
    ++foreign_;
    return;
  }
  if (started_s_ < 0) started_s_ = now_s;
  const bool behind = next_ && s.seq() < *next_;
  char text[256];
  if (writer_ && writer != *writer_) {
    if (behind) {
      std::snprintf(text, sizeof text,
                    "auv/state went back from tick %llu to tick %llu, from another writer (a restarted or a second "
                    "auv_plant/auv_bridge for vehicle %u): the log of this flight ends at tick %llu",
                    static_cast<unsigned long long>(*next_ - 1), static_cast<unsigned long long>(s.seq()),
                    p_.vehicle_id, static_cast<unsigned long long>(*next_ - 1));
      fail(text);
      return;
    }
    if (++source_changes_ > 1) {
      std::snprintf(text, sizeof text,
                    "auv/state of vehicle %u comes from more than one writer (at tick %llu): two vehicle-side "
                    "processes are flying it, and the log cannot tell which one flew",
                    p_.vehicle_id, static_cast<unsigned long long>(s.seq()));
      fail(text);
      return;
    }
    writer_ = writer;
    pending_[s.seq()].discontinuity |= kSourceChanged;
    ++discontinuities_;
    std::snprintf(text, sizeof text,
                  "tick %llu: auv/state comes from another writer from here on (a restarted "
                  "vehicle side)",
                  static_cast<unsigned long long>(s.seq()));
    discontinuity_notes_.push_back(text);
  } else if (behind && last_written_ && s == *last_written_) {
    // The tick last written, again and unchanged: the vehicle side's re-send of the tick that was
    // in hand, delivered after the next one (seen under 20 % packet loss at tick 0, while the plant
    // repeats its first state until every peer answers). It says nothing new, as a re-sent sample
    // of a written tick in slot() does not.
    return;
  } else if (behind) {
    // One writer sends its ticks in order and re-sends only the tick in hand, which is never
    // written before the next one arrives: an older tick from it is its flight starting over.
    std::snprintf(text, sizeof text,
                  "auv/state went back from tick %llu to tick %llu (the vehicle side started its flight over): the "
                  "log of this flight ends at tick %llu",
                  static_cast<unsigned long long>(*next_ - 1), static_cast<unsigned long long>(s.seq()),
                  static_cast<unsigned long long>(*next_ - 1));
    fail(text);
    return;
  }
  if (!writer_) writer_ = writer;
  Pending* p = slot(s.seq());
  if (!p) return;
  // A state the vehicle side itself flagged as implausible never displaces a valid one of the tick.
  const bool flagged = (s.status() & msg::STATUS_IMPLAUSIBLE) != 0;
  if (p->state && flagged && !(p->state->status() & msg::STATUS_IMPLAUSIBLE)) return;
  if (!p->state) {
    p->timing.state_rx_ns = now_ns;
    p->state_arrival_s = now_s;
  }
  p->state = s;
  if (!last_seq_ || s.seq() > *last_seq_) {
    last_seq_ = s.seq();
    last_progress_s_ = now_s;
  }
}

void TickAssembler::on_contact(const msg::TargetContact& c) {
  if (c.vehicle_id() != p_.vehicle_id) {
    ++foreign_;
    return;
  }
  if (Pending* p = slot(c.seq())) p->contact = c;
}

void TickAssembler::on_ref(const msg::HeadingReference& r) {
  if (r.vehicle_id() != p_.vehicle_id) {
    ++foreign_;
    return;
  }
  if (Pending* p = slot(r.seq())) p->ref = r;
}

void TickAssembler::on_rudder(const msg::RudderCommand& u, std::int64_t now_ns, std::uint64_t writer) {
  if (u.vehicle_id() != p_.vehicle_id) {
    ++foreign_;
    return;
  }
  if (Pending* p = slot(u.seq())) {
    // A failsafe answer may be followed by the real one for the same tick: keep the real one.
    auto it = p->rudders.find(writer);
    if (it == p->rudders.end() || it->second.first.failsafe()) p->rudders[writer] = {u, now_ns};
  }
}

std::uint64_t TickAssembler::applied_by(std::uint64_t seq) const {
  const auto next = pending_.find(seq + 1);
  if (next == pending_.end() || !next->second.state) return 0;
  const msg::VehicleState& s = *next->second.state;
  return s.applied_seq() == seq ? s.applied_writer() : 0;
}

Row TickAssembler::make_row(Pending& p, std::uint64_t applied) const {
  Row row;
  TickRecord& t = row.record;
  // The command of the row: the one the vehicle side applied when its state says which; else a
  // real answer before a failsafe one (the only writer, in a sound flight).
  const std::pair<msg::RudderCommand, std::int64_t>* chosen = nullptr;
  std::uint64_t chosen_writer = 0;
  if (applied != 0) {
    const auto it = p.rudders.find(applied);
    if (it != p.rudders.end()) {
      chosen = &it->second;
      chosen_writer = applied;
    }
  } else {
    for (const auto& [w, r] : p.rudders)
      if (!chosen || (chosen->first.failsafe() && !r.first.failsafe())) {
        chosen = &r;
        chosen_writer = w;
      }
  }
  t.state = *p.state;
  t.contact = p.contact ? *p.contact : missing_contact(t.state);
  t.ref = p.ref ? *p.ref : missing_ref(t.state);
  t.rudder = chosen ? chosen->first : missing_rudder(t.state);
  t.missing = (p.contact ? 0 : kMissingContact) | (p.ref ? 0 : kMissingRef) | (chosen ? 0 : kMissingRudder);
  t.discontinuity = p.discontinuity;
  row.timing = p.timing;
  row.timing.rudder_rx_ns = chosen ? chosen->second : 0;
  row.timing.rudder_writer = chosen_writer;
  row.timing.solve_time_us = t.rudder.solve_time_us();
  return row;
}

void TickAssembler::note_jump(const msg::VehicleState& before, Pending& p) {
  const msg::VehicleState& s = *p.state;
  if (s.seq() <= before.seq()) return;
  const double dt = static_cast<double>(s.seq() - before.seq()) * p_.sample_period_s;
  const double moved = std::hypot(s.x() - before.x(), s.y() - before.y());
  const double turned = std::abs(angle_diff(s.psi(), before.psi()));
  const double can_move = p_.max_speed_mps * dt + 1.0;
  const double can_turn = p_.max_turn_rate_radps * dt + 1e-6;
  const bool finite = std::isfinite(moved) && std::isfinite(turned);
  if (finite && moved <= can_move && turned <= can_turn) return;
  p.discontinuity |= kJump;
  ++discontinuities_;
  char text[256];
  std::snprintf(text, sizeof text,
                "tick %llu: a jump no vehicle can make from tick %llu: moved %.1f m (at most %.1f m possible), turned "
                "%.1f deg (at most %.1f deg)",
                static_cast<unsigned long long>(s.seq()), static_cast<unsigned long long>(before.seq()), moved,
                can_move, rad2deg(turned), rad2deg(can_turn));
  discontinuity_notes_.push_back(text);
}

std::vector<Row> TickAssembler::take_final_rows(double now_s) {
  std::vector<Row> rows;
  auto emit = [&](Pending& p) {
    if (last_written_) note_jump(*last_written_, p);
    rows.push_back(make_row(p, applied_by(p.state->seq())));
    last_written_ = *p.state;
    complete_ = rows.back().record.ref.mission_complete() && !(rows.back().record.missing & kMissingRef);
  };
  // The log starts at the vehicle's first state (joined late: where the states start). Not at the
  // first sample of any topic: the MPC's vehicle-missing failsafe names the tick after the last
  // state it saw, and can arrive before the plant's repeated first state.
  if (!next_)
    for (const auto& [seq, p] : pending_)
      if (p.state) {
        next_ = seq;
        break;
      }
  while (next_ && !complete_ && failure_.empty()) {
    auto it = pending_.find(*next_);
    // A tick is final once the vehicle side has moved on (the next state is in) or it is the last:
    // until then a failsafe rudder may still be replaced by the real answer. A tick left without
    // some of its samples (a process was down) is written with what is there, after the grace.
    const auto following = pending_.find(*next_ + 1);
    const bool have = it != pending_.end() && it->second.state;
    const bool final_tick = have && it->second.ref && it->second.ref->mission_complete() &&
                            (!it->second.provisional() || now_s - it->second.state_arrival_s >= p_.grace_s);
    const bool moved_on = have && following != pending_.end() && following->second.state &&
                          (!it->second.provisional() || now_s - following->second.state_arrival_s >= p_.grace_s);
    if (final_tick || moved_on) {
      emit(it->second);
      pending_.erase(it);
      ++*next_;
      continue;
    }
    // Stop waiting for a tick that will not complete: enough later ticks are complete already, or
    // the mission's last tick is in (nothing will come after it). With its state it is written as
    // it is (what never came flagged missing); without one there is nothing to write: skipped.
    std::uint64_t later_complete = 0;
    bool end_is_in = false;
    for (const auto& [seq, p] : pending_)
      if (seq > *next_ && p.complete()) {
        ++later_complete;
        end_is_in = end_is_in || p.ref->mission_complete();
      }
    if (later_complete < p_.skip_after && !end_is_in) break;
    if (have) {
      emit(it->second);
    } else {
      skipped_notes_.push_back(*next_);
      ++skipped_;
    }
    if (it != pending_.end()) pending_.erase(it);
    ++*next_;
  }
  return rows;
}

std::vector<Row> TickAssembler::take_remaining_rows() {
  std::vector<Row> rows;
  for (auto& [seq, p] : pending_) {
    if (!p.state || (next_ && seq < *next_)) continue;
    if (last_written_) note_jump(*last_written_, p);
    rows.push_back(make_row(p, applied_by(seq)));
    last_written_ = *p.state;
  }
  pending_.clear();
  return rows;
}

void TickAssembler::check_stall(double now_s) {
  if (complete_ || !failure_.empty()) return;
  if (started_s_ < 0) started_s_ = now_s;
  char text[256];
  if (!last_seq_) {
    const double limit = p_.startup_timeout_s + p_.stall_timeout_s;
    if (now_s - started_s_ <= limit) return;
    std::snprintf(text, sizeof text,
                  "no auv/state of vehicle %u within %.0f s of the recorder's start: is the vehicle side (auv_plant "
                  "or auv_bridge) running, on the same DDS domain?",
                  p_.vehicle_id, limit);
    fail(text);
    return;
  }
  // The margin lets the vehicle side, which waits stall_timeout_s itself, say why first.
  const double limit = p_.stall_timeout_s + 2.0;
  if (now_s - last_progress_s_ <= limit) return;
  std::snprintf(text, sizeof text,
                "no new auv/state for %.0f s after tick %llu: the vehicle side (auv_plant or auv_bridge) is silent or "
                "gone",
                limit, static_cast<unsigned long long>(*last_seq_));
  fail(text);
}

std::vector<std::uint64_t> TickAssembler::take_skipped_announcements() {
  std::vector<std::uint64_t> out;
  out.swap(skipped_notes_);
  return out;
}

std::vector<std::string> TickAssembler::take_discontinuity_notes() {
  std::vector<std::string> out;
  out.swap(discontinuity_notes_);
  return out;
}

}  // namespace auv::recorder

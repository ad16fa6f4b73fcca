#include "bridge_logic.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "auv/common/angles.hpp"

namespace auv::bridge {

BridgeParams bridge_params(const MissionConfig& mission, double rudder_deadline_s, double silence_timeout_s,
                           double demand_lead_s) {
  BridgeParams p;
  p.sample_period_s = mission.sample_period_s;
  p.ticks = mission.ticks;
  p.vehicle_id = mission.vehicle_id;
  p.realtime = mission.clock == ClockMode::kRealtime;
  p.rudder_deadline_s = rudder_deadline_s;
  p.silence_timeout_s = silence_timeout_s;
  p.demand_lead_s = demand_lead_s;
  p.stall_timeout_s = mission.stall_timeout_s;
  return p;
}

BridgeLogic::BridgeLogic(const BridgeParams& p)
    : p_(p), failsafe_(p.rudder_deadline_s, p.sample_period_s), wait_(plant::kForever, 1.0, p.stall_timeout_s) {}

std::optional<Note> BridgeLogic::check_commanding_writer(bool live) {
  if (!source_.locked() || live) return std::nullopt;
  source_.release();
  return plant::commanding_writer_gone_note(tick(), p_.vehicle_id);
}

Notes BridgeLogic::liveness(double now_s, const std::string& link, const std::function<std::string()>& links) {
  Notes n;
  if (!started_s_) started_s_ = now_s;
  if (!heard_vehicle() && now_s - *started_s_ > p_.startup_timeout_s) {
    const std::string handshake =
        hellos_ == 0 ? ""
                     : " (" + std::to_string(hellos_) +
                           " hellos heard and answered, but no tick sentence tagged under their session key)";
    n.push_back(abort_note(0, "startup",
                           "start-up: no valid sentence from the vehicle within " +
                               std::to_string(static_cast<long long>(p_.startup_timeout_s)) + " s over " + link +
                               handshake));
    return n;
  }
  if (p_.realtime) return n;
  const std::optional<double> since = waiting_since_s();
  if (!since) wait_.end();
  else if (!wait_.waiting() || wait_.since_s() != *since) wait_.begin(*since);
  if (wait_.stalled(now_s)) n.push_back(plant::stall_note(tick(), p_.stall_timeout_s, links()));
  else if (wait_.report_due(now_s)) n.push_back(plant::waiting_note(tick(), now_s - wait_.since_s(), links()));
  return n;
}

std::uint32_t BridgeLogic::state_bits() const {
  std::uint32_t extra = msg::STATUS_HARDWARE;
  if (bridge_failsafe_) extra |= msg::STATUS_FAILSAFE_RUDDER;
  if (link_lost_) extra |= msg::STATUS_FAILSAFE_RUDDER | msg::STATUS_LINK_LOST;
  return extra;
}

msg::VehicleState BridgeLogic::state_now() const {
  msg::VehicleState s = to_state(nav_, p_.vehicle_id, state_bits());
  s.applied_seq(flown_.none ? msg::APPLIED_NONE : flown_.seq);
  s.applied_writer(flown_.none ? 0 : flown_.writer);
  return s;
}

msg::TargetContact BridgeLogic::contact_now() const { return to_contact(*contact_, p_.vehicle_id); }

// Where seq stands against the tick in hand. The mission's ticks are the bridge's own: the first
// is 0, each later one at most seq_window_ahead past the tick in hand (realtime: plus the periods
// the bridge has seen pass since, as the vehicle keeps its own clock through a silence), and none
// at or beyond the mission's tick count.
BridgeLogic::SeqClass BridgeLogic::classify(std::uint64_t seq, double now_s) const {
  const std::uint64_t base = tick_.value_or(0);
  if (tick_ && seq < base) return SeqClass::kPast;
  if (tick_ && seq == base) return SeqClass::kCurrent;
  std::uint64_t horizon = base + p_.seq_window_ahead;
  if (tick_ && p_.realtime && now_s > nav_time_s_) {
    const double elapsed = std::floor((now_s - nav_time_s_) / p_.sample_period_s);
    horizon += static_cast<std::uint64_t>(std::min(elapsed, static_cast<double>(p_.ticks)));
  }
  if (seq > horizon || seq >= p_.ticks) return SeqClass::kFuture;
  return SeqClass::kAhead;
}

double BridgeLogic::reference_dt_s(const link::NavSentence& n) const {
  return reference_ ? static_cast<double>(n.seq - reference_->seq) * p_.sample_period_s : 0.0;
}

double BridgeLogic::jump_budget_at(const link::NavSentence& n) const {
  return reference_ ? link::refilled_jump_budget_m(jump_budget_m_, reference_dt_s(n), p_.plausibility)
                    : p_.plausibility.max_position_jump_m;
}

// A sentence the sequence rules take: the vehicle is alive.
void BridgeLogic::hear(double now_s, Actions& a) {
  last_heard_s_ = now_s;
  if (link_lost_) {
    link_lost_ = false;
    a.link_restored = true;
  }
}

void BridgeLogic::start_tick(const link::NavSentence& n, double now_s, Actions& a) {
  if (tick_ && !demand_) {
    // The vehicle moved on before this tick was answered; it has applied its own watchdog. Count
    // the tick as missed so the failsafe decision of the next one is the plant's.
    const auto d = failsafe_.decide(false, 0.0);
    applied_ = failsafe_.applied(false, 0, 0, d);
    bridge_failsafe_ = d.failsafe;
    if (d.failsafe) ++failsafe_ticks_;
    ++missed_ticks_;
    a.rudder_missed = true;
  }
  if (const std::string mismatch = rudder_mismatch_of(n); !mismatch.empty()) {
    ++rudder_mismatches_;
    a.rudder_mismatch = mismatch;
  }
  if (tick_) flown_ = applied_;  // the answer of the tick before is what flew up to this one
  previous_demand_ = tick_ && n.seq == *tick_ + 1 ? demand_ : std::nullopt;
  tick_ = n.seq;
  nav_ = n;
  jump_budget_m_ =
      reference_
          ? std::max(0.0, jump_budget_at(n) - link::position_jump_m(*reference_, n, reference_dt_s(n), p_.plausibility))
          : p_.plausibility.max_position_jump_m;
  reference_ = n;
  flagged_.erase(flagged_.begin(), flagged_.upper_bound(n.seq));
  demand_.reset();
  contact_.reset();
  if (early_contact_ && early_contact_->seq == n.seq) contact_ = early_contact_;
  if (early_contact_ && early_contact_->seq <= n.seq) early_contact_.reset();
  nav_time_s_ = now_s;
  resend_at_s_ = now_s + p_.resend_period_s;
  a.state = state_now();
  if (contact_) a.contact = contact_now();
}

std::string BridgeLogic::rudder_mismatch_of(const link::NavSentence& n) const {
  // Only from one tick to the next, after a demand was sent, and not when the vehicle's own
  // watchdog has taken the rudder (then it heads for neutral, no demand). The rudder slews from
  // where it was toward the demand it holds: the last one, or (until that arrived) the one before.
  if (!tick_ || n.seq != *tick_ + 1 || !demand_ || (n.status & msg::STATUS_FAILSAFE_RUDDER)) return "";
  double lo = std::min(nav_.rudder_rad, demand_->delta_rad), hi = std::max(nav_.rudder_rad, demand_->delta_rad);
  if (previous_demand_) {
    lo = std::min(lo, previous_demand_->delta_rad);
    hi = std::max(hi, previous_demand_->delta_rad);
  }
  const double tol = deg2rad(kRudderMismatchToleranceDeg);
  if (n.rudder_rad >= lo - tol && n.rudder_rad <= hi + tol) return "";
  char text[256];
  std::snprintf(text, sizeof text,
                "the vehicle's rudder at tick %llu is %.1f deg, outside the %.1f..%.1f deg its rudder of tick %llu "
                "and this bridge's demands could give: it flies a demand this bridge did not send",
                static_cast<unsigned long long>(n.seq), rad2deg(n.rudder_rad), rad2deg(lo), rad2deg(hi),
                static_cast<unsigned long long>(nav_.seq));
  return text;
}

void BridgeLogic::answer(const plant::RudderFailsafe::Decision& d, Actions& a, bool received, std::uint64_t cmd_seq,
                         std::uint64_t writer) {
  applied_ = failsafe_.applied(received, cmd_seq, writer, d);
  link::DemandSentence s;
  s.seq = *tick_;
  s.stamp_s = nav_.stamp_s;
  s.delta_rad = d.command;
  s.failsafe = d.failsafe;
  demand_ = s;
  a.demand = s;
  bridge_failsafe_ = d.failsafe;
  if (d.failsafe) ++failsafe_ticks_;
  ++answered_count_;
  if (*tick_ + 1 >= p_.ticks || (complete_at_ && *tick_ >= *complete_at_)) done_ = true;
}

void BridgeLogic::complete_at(std::uint64_t seq) {
  if (!complete_at_ || seq < *complete_at_) complete_at_ = seq;
  // Past the marked tick, or on it with its demand sent: nothing more is flown for this mission.
  if (tick_ && (*tick_ > *complete_at_ || (*tick_ == *complete_at_ && demand_))) done_ = true;
}

Actions BridgeLogic::on_sentence(const link::Sentence& s, double now_s) {
  Actions a;
  if (!link::is_tick_sentence(s) || std::holds_alternative<link::DemandSentence>(s)) {
    // Only the bridge sends demands and hello answers: this is an echo or a confused peer, and no
    // sign of the vehicle. A hello comes here only on a link without a key (no handshake to run).
    ++unexpected_;
    a.unexpected_sentence = true;
    return a;
  }
  if (done_) return a;
  const std::uint64_t seq = link::tick_seq(s);
  const SeqClass where = classify(seq, now_s);
  if (where == SeqClass::kPast || where == SeqClass::kFuture) {
    // A replay, a confused or a forged sender: never the tick's data, and no sign of life.
    (where == SeqClass::kPast ? a.past_seq : a.future_seq) = true;
    ++(where == SeqClass::kPast ? past_seq_ : future_seq_);
    a.dropped_seq = seq;
    return a;
  }
  const auto* n = std::get_if<link::NavSentence>(&s);
  if (n && where == SeqClass::kAhead) {
    a.implausible = link::check_plausibility(reference_ ? &*reference_ : nullptr, *n, reference_dt_s(*n),
                                             p_.plausibility, jump_budget_at(*n));
    if (a.implausible) {
      // Published for what it is, so the log shows it; guidance and the MPC do not use it. The
      // vehicle's real sentence of that tick is still taken. No sign of life: a vehicle that sends
      // only nonsense is as good as silent, and the silence failsafe applies. Not published before
      // the first tick: the recorder's log starts at the first state it sees, which must be tick 0's.
      ++implausible_;
      if (tick_ && flagged_.insert(n->seq).second)
        a.state = to_state(*n, p_.vehicle_id, state_bits() | msg::STATUS_IMPLAUSIBLE);
      return a;
    }
  }
  hear(now_s, a);
  if (n) {
    if (where == SeqClass::kAhead) {
      start_tick(*n, now_s, a);
    } else {
      // The vehicle asks again: its demand was lost on the way. Rate-limited, so a replayed
      // $PAUVN cannot turn into a flood of demands.
      ++repeated_nav_;
      if (demand_ && now_s - demand_resent_s_ >= p_.min_demand_resend_s) {
        a.demand = *demand_;
        demand_resent_s_ = now_s;
        ++demand_resends_;
      }
    }
    return a;
  }
  const auto& c = std::get<link::ContactSentence>(s);
  if (where == SeqClass::kAhead) {
    early_contact_ = c;  // kept for its tick
  } else if (!contact_) {
    contact_ = c;
    a.contact = contact_now();
  } else {
    ++repeated_seq_;
    a.repeated_seq = true;
    a.dropped_seq = seq;
  }
  return a;
}

Actions BridgeLogic::on_hello(const link::HelloOutcome& h, double now_s) {
  Actions a;
  ++hellos_;
  if (h.kind == link::HelloKind::kForeign) {
    ++foreign_hellos_;
    a.foreign_hello = h.vehicle_nonce;
    constexpr std::size_t kMaxNoncesSaid = 64;  // beyond: counted and logged, no more events
    if (foreign_said_.size() < kMaxNoncesSaid && foreign_said_.insert(h.vehicle_nonce).second) a.first_foreign = true;
    return a;
  }
  if (!h.answer) return a;
  // A repeated hello is answered again (its answer was lost), but a replayed one cannot turn into a
  // flood of answers: one per nonce every min_demand_resend_s.
  constexpr std::size_t kMaxNoncesTimed = 64;
  const auto it = answered_at_s_.find(h.vehicle_nonce);
  if (it != answered_at_s_.end() && now_s - it->second < p_.min_demand_resend_s) return a;
  if (it == answered_at_s_.end() && answered_at_s_.size() >= kMaxNoncesTimed) answered_at_s_.clear();
  answered_at_s_[h.vehicle_nonce] = now_s;
  a.hello_answer = h.answer;
  ++hello_answers_;
  return a;
}

void BridgeLogic::session_started(const link::Nonce& vehicle_nonce, const link::Nonce& bridge_nonce) {
  session_vehicle_nonce_ = vehicle_nonce;
  session_bridge_nonce_ = bridge_nonce;
}

Actions BridgeLogic::on_refused_tags(std::uint64_t bad_tags, double now_s) {
  Actions a;
  if (bad_tags <= refused_tags_said_ || now_s - refused_tags_said_s_ < kRefusedTagsNotePeriodS) return a;
  a.refused_tags = bad_tags - refused_tags_said_;
  refused_tags_said_ = bad_tags;
  refused_tags_said_s_ = now_s;
  return a;
}

Actions BridgeLogic::on_rudder(const msg::RudderCommand& cmd, std::uint64_t writer) {
  Actions a;
  if (!tick_ || demand_ || done_) return a;
  if (cmd.vehicle_id() != p_.vehicle_id || cmd.seq() != *tick_) return a;  // not ours, or stale
  if (!std::isfinite(cmd.delta()) || std::abs(cmd.delta()) > deg2rad(90.0)) {
    ++rejected_;
    a.rejected_command = true;
    return a;
  }
  // As auv_plant: a failsafe command (the MPC's wall-clock watchdog) is no answer. The tick waits for
  // the real one: in lockstep as long as it takes, in realtime until the demand is due (on_time),
  // when it flies as a missing command. It never makes its writer the commanding one.
  const bool other_writer = source_.locked() && *source_.locked() != writer;
  if (cmd.failsafe() && !other_writer) return a;
  if (other_writer || !source_.admits(writer)) {
    ++second_writer_;
    a.second_writer = true;
    return a;
  }
  answer(failsafe_.decide(true, cmd.delta()), a, true, cmd.seq(), writer);
  return a;
}

Actions BridgeLogic::on_time(double now_s) {
  Actions a;
  if (done_ || !tick_) return a;
  if (!link_lost_ && now_s - last_heard_s_ > p_.silence_timeout_s) {
    link_lost_ = true;
    ++link_lost_events_;
    reference_.reset();
    a.link_lost = true;
    a.state = state_now();
    if (!demand_) {
      auto d = failsafe_.decide(false, 0.0);
      d.command = 0.0;  // a silent vehicle gets neutral at once, not the held command
      d.failsafe = true;
      answer(d, a);
    }
  }
  if (!demand_) {
    if (p_.realtime) {
      if (now_s >= nav_time_s_ + p_.sample_period_s - p_.demand_lead_s) {
        answer(failsafe_.decide(false, 0.0), a);
        ++missed_ticks_;
        a.rudder_missed = true;
      }
    } else if (now_s >= resend_at_s_) {
      a.state = state_now();
      if (contact_) a.contact = contact_now();
      resend_at_s_ = now_s + p_.resend_period_s;
    }
  }
  return a;
}

double BridgeLogic::next_event_s() const {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  if (done_ || !tick_) return kNever;
  double t = link_lost_ ? kNever : last_heard_s_ + p_.silence_timeout_s;
  if (!demand_) t = std::min(t, p_.realtime ? nav_time_s_ + p_.sample_period_s - p_.demand_lead_s : resend_at_s_);
  return t;
}

msg::VehicleState to_state(const link::NavSentence& n, std::uint32_t vehicle_id, std::uint32_t extra_status) {
  msg::VehicleState s;
  s.vehicle_id(vehicle_id);
  s.seq(n.seq);
  s.stamp(n.stamp_s);
  s.x(n.x_m);
  s.y(n.y_m);
  s.psi(n.psi_rad);
  s.u(n.u_mps);
  s.v(n.v_mps);
  s.r(n.r_radps);
  s.p(n.p_radps);
  s.phi(n.phi_rad);
  s.rudder(n.rudder_rad);
  s.status(n.status | extra_status);
  return s;
}

msg::TargetContact to_contact(const link::ContactSentence& c, std::uint32_t vehicle_id) {
  msg::TargetContact m;
  m.vehicle_id(vehicle_id);
  m.seq(c.seq);
  m.stamp(c.stamp_s);
  m.x(c.x_m);
  m.y(c.y_m);
  m.valid(c.valid);
  m.range(c.range_m);
  m.bearing(c.bearing_rad);
  return m;
}

link::NavSentence to_nav(const msg::VehicleState& s) {
  link::NavSentence n;
  n.seq = s.seq();
  n.stamp_s = s.stamp();
  n.x_m = s.x();
  n.y_m = s.y();
  n.psi_rad = s.psi();
  n.u_mps = s.u();
  n.v_mps = s.v();
  n.r_radps = s.r();
  n.p_radps = s.p();
  n.phi_rad = s.phi();
  n.rudder_rad = s.rudder();
  n.status = s.status();
  return n;
}

link::ContactSentence to_sentence(const msg::TargetContact& c) {
  link::ContactSentence s;
  s.seq = c.seq();
  s.stamp_s = c.stamp();
  s.x_m = c.x();
  s.y_m = c.y();
  s.valid = c.valid();
  s.range_m = c.range();
  s.bearing_rad = c.bearing();
  return s;
}

msg::RudderCommand to_command(const link::DemandSentence& d, std::uint32_t vehicle_id) {
  msg::RudderCommand c;
  c.vehicle_id(vehicle_id);
  c.seq(d.seq);
  c.stamp(d.stamp_s);
  c.delta(d.delta_rad);
  c.solver(msg::SOLVER_GA);
  c.cost(std::nan(""));
  c.optimal_cost(std::nan(""));
  c.solve_time_us(0.0);
  c.failsafe(false);
  return c;
}

Notes BridgeLogic::notes(const Actions& a) const {
  Notes n;
  const std::string tick = std::to_string(this->tick()), seq = std::to_string(a.dropped_seq);
  const std::uint64_t k = this->tick();
  if (a.rudder_missed)
    n.push_back(warning_note(
        k, "missed", "no rudder command for tick " + tick + " in time: the failsafe decision goes to the vehicle"));
  if (a.rejected_command)
    n.push_back(warning_note(k, "invalid_command", "rejected a rudder command (NaN, inf or beyond 90 deg)"));
  if (a.past_seq)
    n.push_back(warning_note(k, "past_seq",
                             "dropped a sentence of seq " + seq + ", before the tick in hand " + tick + " (past_seq)"));
  if (a.future_seq)
    n.push_back(warning_note(k, "future_seq",
                             "dropped a sentence of seq " + seq + ", beyond the window ahead of tick " + tick +
                                 " or the mission's end (future_seq)"));
  if (a.repeated_seq)
    n.push_back(warning_note(k, "repeated_seq", "dropped a repeated $PAUVS of tick " + seq + " (repeated_seq)"));
  if (a.implausible)
    n.push_back(warning_note(k, "implausible",
                             "a $PAUVN the vehicle cannot have reached from tick " + tick + " (" +
                                 link::to_string(a.implausible->rule) + ": " + a.implausible->detail +
                                 "): published flagged STATUS_IMPLAUSIBLE, not taken"));
  if (a.rudder_mismatch) n.push_back(warning_note(k, "rudder_mismatch", *a.rudder_mismatch));
  if (a.unexpected_sentence)
    n.push_back(
        warning_note(k, "unexpected_sentences",
                     "dropped a $PAUVR or $PAUVA from the vehicle's side (an echo on the line?), or a $PAUVH on a "
                     "link without a key"));
  if (a.foreign_hello) {
    const std::string session = session_vehicle_nonce_ ? link::nonce_prefix(*session_vehicle_nonce_) : "?";
    const std::string text = "a hello ($PAUVH) of vehicle nonce " + link::nonce_prefix(*a.foreign_hello) +
                             " while the session of nonce " + session +
                             " runs: another run's (a recording?), not answered (foreign_hello)";
    n.push_back(warning_note(k, a.first_foreign ? "foreign_hello" : "foreign_hellos", text));
  }
  if (a.refused_tags > 0)
    n.push_back(warning_note(k, "bad_tag",
                             std::to_string(a.refused_tags) + " more sentences refused for their tag (" +
                                 std::to_string(refused_tags_said_) +
                                 " in all): tagged under another key, or under another run's session key (a "
                                 "recording of another mission?) (bad_tag)"));
  if (a.link_lost) {
    char silence[32];
    std::snprintf(silence, sizeof silence, "%g", p_.silence_timeout_s);
    n.push_back(warning_note(k, "link_lost",
                             "no valid sentence from the vehicle for " + std::string(silence) + " s at tick " + tick +
                                 ": auv/state flagged failsafe + link lost, rudder neutral"));
  }
  if (a.link_restored) n.push_back(warning_note(k, "link_restored", "the vehicle speaks again at tick " + tick));
  return n;
}

bool BridgeLogic::log_only(const Note& n) {
  return n.code == "past_seq" || n.code == "future_seq" || n.code == "repeated_seq" || n.code == "implausible" ||
         n.code == "unexpected_sentences" || n.code == "foreign_hellos";
}

std::uint64_t BridgeLogic::count_of(const Note& n) const {
  for (const auto& [name, value] : counters())
    if (name == n.code) return value;
  return 0;
}

std::string BridgeLogic::done_text() const {
  const std::string answered = std::to_string(answered_count_) + " ticks answered";
  if (complete_at_ && *complete_at_ + 1 < p_.ticks)
    return "mission complete at tick " + std::to_string(*complete_at_) + " (guidance), " + answered;
  return "mission done, " + answered;
}

Counters BridgeLogic::counters() const {
  return {{"ticks_answered", answered_count_},
          {"failsafe_ticks", failsafe_ticks_},
          {"missed_commands", missed_ticks_},
          {"rejected_invalid_commands", rejected_},
          {"link_lost", link_lost_events_},
          {"unexpected_sentences", unexpected_},
          {"past_seq", past_seq_},
          {"future_seq", future_seq_},
          {"repeated_seq", repeated_seq_},
          {"implausible", implausible_},
          {"rudder_mismatch", rudder_mismatches_},
          {"repeated_navigation", repeated_nav_},
          {"demand_resends", demand_resends_},
          {"second_writer_commands", second_writer_},
          {"hellos", hellos_},
          {"hello_answers", hello_answers_},
          {"foreign_hellos", foreign_hellos_}};
}

std::string BridgeLogic::summary(const std::string& program, std::uint64_t send_failures, std::uint64_t dropped,
                                 const std::string& dropped_classes) const {
  const auto n = [](std::uint64_t v) { return std::to_string(v); };
  const std::string handshake =
      hellos_ == 0 && !session_vehicle_nonce_
          ? ""
          : program + ": handshake: " +
                (session_vehicle_nonce_ ? "session of vehicle nonce " + link::nonce_prefix(*session_vehicle_nonce_) +
                                              ", bridge nonce " + link::nonce_prefix(*session_bridge_nonce_)
                                        : std::string("no session")) +
                "; " + n(hellos_) + " hellos, " + n(hello_answers_) + " answered, foreign_hello " + n(foreign_hellos_) +
                " (another run's, not answered)\n";
  return program + ": " + n(answered_count_) + " ticks answered, " + n(failsafe_ticks_) + " failsafe ticks, " +
         n(missed_ticks_) + " missed rudder deadlines, " + n(rejected_) + " rejected commands, link lost " +
         n(link_lost_events_) + " times, " + n(send_failures) + " send failures\n" + program +
         ": dropped lines: " + n(dropped) + " (" + dropped_classes + "), " + n(unexpected_) +
         " unexpected sentences\n" + program + ": sequence: past_seq " + n(past_seq_) + ", future_seq " +
         n(future_seq_) + ", repeated_seq " + n(repeated_seq_) + " (dropped); implausible " + n(implausible_) +
         " (flagged, not taken); " + n(repeated_nav_) + " repeated navigation sentences, " + n(demand_resends_) +
         " demands re-sent\n" + program + ": rudder_mismatch " + n(rudder_mismatches_) +
         " (ticks whose rudder no demand of this bridge could give)\n" + handshake;
}

}  // namespace auv::bridge

#include "flight.hpp"

#include <chrono>
#include <cstdio>
#include <string>

#include "auv/common/failsafe.hpp"
#include "guidance_logic.hpp"
#include "mpc_logic.hpp"
#include "plant_logic.hpp"
#include "vehicle_ticks.hpp"

namespace auv::sim {

namespace {

// An event as the process named source publishes it on auv/event, for events.csv.
auv::msg::MissionEvent event(const auv::MissionConfig& mission, const auv::msg::VehicleState& s, const char* source,
                             bool abort, const std::string& code, const std::string& text) {
  auv::msg::MissionEvent e;
  e.vehicle_id(mission.vehicle_id);
  e.seq(s.seq());
  e.stamp(s.stamp());
  e.source(source);
  e.severity(abort ? auv::msg::EVENT_ABORT : auv::msg::EVENT_WARNING);
  e.code(code);
  e.text(text.substr(0, 400));
  return e;
}

}  // namespace

// The logic objects of the distributed processes, through the same tick protocol (VehicleTicks) and
// answering rules (GuidanceAnswering, MpcAnswering), exactly as they run in lockstep: every answer
// comes at once, on a simulated clock of one sample period a tick.
Flight fly(const auv::MissionConfig& mission, const std::string& out, bool quiet) {
  const double deadline_s = auv::failsafe::deadline_s(mission.sample_period_s);
  auv::plant::PlantLogic plant(mission, deadline_s);
  auv::plant::TickRules rules = auv::plant::plant_tick_rules(mission, auv::plant::kForever);
  rules.realtime = false;  // no command is ever late here
  auv::plant::VehicleTicks ticks(rules);
  auv::guidance::GuidanceAnswering guidance(mission, deadline_s, 0.0);
  auv::mpc::MpcAnswering mpc(mission, deadline_s, 0.0);
  auv::recorder::MissionLog log(mission, out);
  const auto t0 = std::chrono::steady_clock::now();
  Flight f;
  // What the processes say on auv/event, written to events.csv as the recorder writes it.
  const auto say = [&](const auv::Notes& notes, const auv::msg::VehicleState& s, const char* source) {
    for (const auv::Note& n : notes) {
      log.write_event(event(mission, s, source, n.abort(), n.code, n.text));
      if (!quiet) std::fprintf(stderr, "\nauv_sim: %s: %s\n", source, n.text.c_str());
    }
  };
  const auto unused_names = [](std::uint64_t) { return std::string("auv_mpc"); };
  auv::recorder::TickRecord t;  // the tick in hand as the recorder assembles it
  auv::plant::TickActions a = ticks.start(0.0);
  for (;;) {
    const double now = static_cast<double>(ticks.tick()) * mission.sample_period_s;
    if (a.fly) {
      log.write(t, [&] {
        auv::recorder::TickTiming timing;
        timing.solve_time_us = t.rudder.solve_time_us();
        return timing;
      }());
      for (const auto& note : log.take_limit_cycle_notes())
        say({auv::warning_note(t.state.seq(), note.code, note.text)}, t.state, "auv_sim");
      if (const std::string fault = plant.advance(&t.rudder); !fault.empty() && !ticks.completed_at()) {
        f.outcome = {auv::recorder::Outcome::kAborted, "auv_sim: " + fault};
        break;
      }
      if (!quiet && (plant.seq() % 100 == 0 || ticks.completed_at()))
        std::fprintf(stderr, "\r[%s] tick %llu/%llu  x %8.1f m  y %7.1f m", mission.name.c_str(),
                     static_cast<unsigned long long>(plant.seq()), static_cast<unsigned long long>(mission.ticks),
                     t.state.x(), t.state.y());
    }
    if (a.done || !a.publish) break;  // the flight is over (a lockstep flight never waits here)
    // The tick goes out; guidance and the MPC answer it (a repeat: the same answer).
    t = auv::recorder::TickRecord{};
    t.state = plant.state();
    t.contact = plant.contact();
    auv::Notes notes;
    guidance.take_state(t.state, now, notes);
    guidance.take_contact(t.contact, notes);
    auv::guidance::GuidanceStep g = guidance.answer(now);
    say(notes, t.state, "auv_guidance");
    say(g.notes, t.state, "auv_guidance");
    if (g.abort) {  // not answered: logged with its state and contact only, as the recorder logs it
      t.ref = auv::recorder::missing_ref(t.state);
      t.rudder = auv::recorder::missing_rudder(t.state);
      t.missing = auv::recorder::kMissingRef | auv::recorder::kMissingRudder;
      log.write(t, auv::recorder::TickTiming{});
      f.outcome = {auv::recorder::Outcome::kAborted, "auv_guidance: " + g.notes.back().text};
      break;
    }
    if (g.ref) {
      t.ref = *g.ref;
      if (g.ref->mission_complete()) ticks.complete_at(g.ref->seq());
    }
    notes.clear();
    mpc.take_state(t.state, now, notes);
    mpc.take_ref(t.ref, notes);
    auv::mpc::MpcStep m = mpc.answer(now);
    say(notes, t.state, "auv_mpc");
    say(m.notes, t.state, "auv_mpc");
    if (!m.command || plant.take(*m.command, 1, unused_names).verdict != auv::plant::CommandVerdict::kAccepted) {
      f.outcome = {auv::recorder::Outcome::kAborted,
                   "auv_sim: tick " + std::to_string(plant.seq()) + " was not answered"};
      break;
    }
    t.rudder = *m.command;
    a = ticks.answered(now);
  }
  if (f.outcome.outcome == auv::recorder::Outcome::kInProgress) f.outcome = log.metrics().judge_end();
  log.write_metrics(f.outcome, 0);
  f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  f.summary = log.metrics().summary();
  return f;
}

}  // namespace auv::sim

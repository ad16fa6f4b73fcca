// The mission log: one CSV row per tick with every field of the four topics (log.csv), the wall-clock
// measurements kept apart (timing.csv, so that log.csv of a lockstep run is reproducible bit for bit),
// and the metrics summary (metrics.json). Used by auv_recorder and auv_sim alike.
#pragma once

#include <cmath>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "auv/common/exit_codes.hpp"
#include "auv/common/mission_config.hpp"
#include "auv/common/runtime.hpp"
#include "auv_msgs/auv_msgs.h"
#include "oscillation.hpp"

namespace auv::recorder {

// Bits of TickRecord::missing: samples of the tick that never arrived (the row then carries NaN for
// their values). The plant moved on without them: a process was down, or a sample was lost.
constexpr std::uint32_t kMissingContact = 1;
constexpr std::uint32_t kMissingRef = 2;
constexpr std::uint32_t kMissingRudder = 4;

struct TickRecord {
  msg::VehicleState state;
  msg::TargetContact contact;
  msg::HeadingReference ref;
  msg::RudderCommand rudder;
  std::uint32_t missing = 0;
  std::uint32_t discontinuity = 0;  // bits of tick_assembler.hpp: a jump, or a new source of auv/state
};

// Placeholders for samples that never arrived: NaN values, so nothing reads as a real measurement.
msg::TargetContact missing_contact(const msg::VehicleState& s);
msg::HeadingReference missing_ref(const msg::VehicleState& s);
msg::RudderCommand missing_rudder(const msg::VehicleState& s);

// Wall-clock facts of one tick, in CLOCK_MONOTONIC ns (0 when unknown).
struct TickTiming {
  double solve_time_us = 0;
  std::int64_t state_rx_ns = 0;
  std::int64_t rudder_rx_ns = 0;
  std::uint64_t rudder_writer = 0;  // which writer the row's command came from (dds::writer_id; 0: none)
};

// How a mission ended. in_progress only in the metrics.json written while it flies. goal_missed: the
// mission ended (every waypoint accepted) without its goal, the vehicle not calm; tick_limit: its
// ticks ran out before the goal.
enum class Outcome { kInProgress, kGoalReached, kTickLimit, kAborted, kGoalMissed };
const char* to_string(Outcome o);  // in_progress, goal_reached, tick_limit, aborted, goal_missed
// The exit code of auv_recorder, auv_sim and run_mission.sh for that outcome: 0 goal reached,
// 3 tick limit or goal missed (flown to the end, goal not reached), 4 aborted.
int exit_code(Outcome o);
using ::auv::kExitAborted;    // exit_codes.hpp
using ::auv::kExitTickLimit;  // exit_codes.hpp

struct MissionOutcome {
  Outcome outcome = Outcome::kInProgress;
  std::string reason;  // for a person: why, with the figures that decided it
};

// The headline figures of a run (NaN where they do not apply).
struct Summary {
  std::uint64_t ticks = 0;
  double cross_track_mse_m2 = 0;
  double rudder_std_deg = 0, rudder_max_abs_deg = 0;
  std::uint32_t waypoints_reached = 0, waypoints_total = 0;
  double offset_final_m = 0, offset_rms_last_100_m = 0;
  double ratio_p50 = 0, ratio_p99 = 0;
  double solve_us_p50 = 0;
  std::uint64_t failsafe_ticks = 0;
  std::uint64_t rows_with_missing = 0;
  std::uint64_t discontinuities = 0;
  // Over the goal's last hold_s: max - min of the rudder command and of the heading error [deg].
  double calm_rudder_swing_deg = 0, calm_heading_swing_deg = 0;
  // Ticks flown in a sustained oscillation (rudder or heading), and the last one seen [deg, s].
  std::uint64_t limit_cycle_ticks = 0;
  double limit_cycle_amplitude_deg = 0, limit_cycle_period_s = 0;
  double rudder_std_last_100_deg = 0;
  // Rudder effort that does not grow with the mission's length: sum |delta u| of the commands per
  // km through the water (surge speed x T: noise on the position fixes would add distance).
  double rudder_effort_deg_per_km = 0;
  double distance_m = 0;
};

// The figures of metrics.json, accumulated tick by tick. Pure computation.
class Metrics {
 public:
  struct Sample {  // one tick of the goal's hold window
    std::uint64_t seq;
    double rudder_deg, heading_error_deg;  // NaN when the tick's command or reference is missing
  };
  explicit Metrics(const MissionConfig& mission);
  void add(const TickRecord& t, const TickTiming& timing);
  Summary summary() const;
  // What the processes reported (auv/event, auv/counters), for metrics.json.
  void add_event(const msg::MissionEvent& e);
  void set_process_counters(const msg::ProcessCounters& c);
  // The processes whose latest counters are not yet their flight's final figures (auv/counters
  // final_figures). After an abort, figures for tick last_seq or later will do: a process still
  // flying publishes no final ones.
  std::vector<std::string> counters_not_final(std::uint64_t last_seq, bool aborted) const;
  // The outcome of a mission that has flown its last tick (the goal, or the tick limit), and the
  // ticks a flood cost it.
  MissionOutcome judge_end() const;
  // What a person should hear of since the last call: a sustained oscillation that began (code
  // limit_cycle, with its amplitude and period), one that ended (limit_cycle_ended). For auv/event.
  struct Note {
    std::string code, text;
  };
  std::vector<Note> take_limit_cycle_notes();
  // The JSON document (SI units unless the key says otherwise).
  std::string json(const MissionOutcome& outcome, std::uint64_t skipped_ticks) const;
  std::uint64_t ticks() const { return ticks_; }
  // The last tick added.
  std::uint64_t last_seq() const { return last_seq_; }

 private:
  MissionConfig mission_;
  std::uint64_t ticks_ = 0;
  std::uint64_t failsafe_ticks_ = 0;
  std::uint64_t rows_with_missing_ = 0;
  std::uint64_t discontinuities_ = 0;
  std::vector<std::uint64_t> discontinuity_ticks_;
  std::vector<double> rudder_deg_, solve_us_, ratio_, xte2_, offset_;
  double rudder_moves_deg_ = 0, distance_m_ = 0;  // sum |delta u|, distance through the water
  std::uint32_t waypoints_reached_ = 0;
  std::vector<double> accept_distance_m_;
  double last_stamp_ = 0;
  std::uint64_t last_seq_ = 0;
  std::uint64_t held_ticks_ = 0;  // cable: trailing ticks biased with |offset error| within the goal's tolerance
  // Of those, ticks without a reference, kept by the bound: last |offset error| + distance moved.
  std::uint64_t bridged_in_hold_ = 0;
  double hold_bound_m_ = INFINITY, hold_x_ = 0, hold_y_ = 0;
  bool have_hold_position_ = false;
  void watch_hold(const TickRecord& t);
  std::string bridged_text() const;
  std::string flood_text() const;
  MissionOutcome judge_goal() const;  // judge_end without what the flight cost
  std::uint64_t last_waypoint_seq_ = 0;
  // The calm vehicle of the goal and the limit-cycle watch (GoalParams).
  void watch_calm(const TickRecord& t);
  std::string calm_problem() const;      // "" when the last hold_s was calm
  bool limit_cycle_in_window() const;    // one was sustained within the goal's window
  std::string limit_cycle_text() const;  // "rudder +/-24.9 deg, period 14.5 s"
  double rudder_swing_deg() const;       // max - min over the last hold_s
  double heading_swing_deg() const;
  std::size_t window_ticks_;
  std::deque<Sample> window_;  // the last hold_s
  OscillationDetector rudder_osc_, heading_osc_;
  bool in_limit_cycle_ = false;
  std::uint64_t limit_cycle_ticks_ = 0;
  std::uint64_t limit_cycle_first_seq_ = 0, limit_cycle_last_seq_ = 0;
  bool limit_cycle_seen_ = false;
  // The last one seen: of the rudder (else of the heading error), its amplitude and period.
  bool limit_cycle_of_rudder_ = false;
  double limit_cycle_amplitude_deg_ = 0, limit_cycle_period_s_ = 0;
  std::vector<Note> limit_cycle_notes_;
  std::map<std::string, std::uint64_t> events_by_code_;  // "auv_plant.missed"
  std::vector<std::string> aborts_;                      // "auv_plant: text"
  struct ProcessFigures {
    std::uint64_t seq = 0;
    bool final_figures = false;
    std::vector<std::pair<std::string, std::uint64_t>> counters;
  };
  std::map<std::string, ProcessFigures> processes_;
};

// Percentile by linear interpolation between order statistics (p in [0, 100]); NaN when empty.
double percentile(std::vector<double> v, double p);

// The results files of one vehicle's flight. Every write is whole or not at all: on a storage error
// (disk full) the files end with their last whole row, metrics.json keeps its last complete
// version, and StorageError names the file and the reason.
class MissionLog {
 public:
  // Creates out_dir/log.csv, timing.csv and events.csv (out_dir must exist).
  MissionLog(const MissionConfig& mission, const std::string& out_dir);
  MissionLog(const MissionLog&) = delete;
  MissionLog& operator=(const MissionLog&) = delete;
  // Appends a row to log.csv and timing.csv, each reaching the kernel at once, so that a killed
  // run keeps every tick written.
  void write(const TickRecord& t, const TickTiming& timing);
  // Appends the event to events.csv and counts it.
  void write_event(const msg::MissionEvent& e);
  void set_process_counters(const msg::ProcessCounters& c) { metrics_.set_process_counters(c); }
  std::vector<Metrics::Note> take_limit_cycle_notes() { return metrics_.take_limit_cycle_notes(); }
  // Writes metrics.json atomically (called periodically).
  void write_metrics(const MissionOutcome& outcome, std::uint64_t skipped_ticks);
  // The last metrics.json: on a full disk with the reserve taken at the start given back, so a run
  // whose disk filled up still ends with its final outcome, not the last periodic in_progress.
  void write_final_metrics(const MissionOutcome& outcome, std::uint64_t skipped_ticks);
  const Metrics& metrics() const { return metrics_; }
  const std::string& dir() const { return dir_; }

  static const char* header();
  static const char* events_header();

 private:
  std::string dir_;
  SpaceReserve reserve_;  // first: taken before the other files grow
  RecordFile log_, timing_, events_;
  Metrics metrics_;
};

}  // namespace auv::recorder

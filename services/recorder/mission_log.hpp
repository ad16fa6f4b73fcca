// The mission log: one CSV row per tick with every field of the four topics (log.csv), the wall-clock
// measurements kept apart (timing.csv, so that log.csv of a lockstep run is reproducible bit for bit),
// and the metrics summary (metrics.json). Used by auv_recorder and auv_sim alike.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "auv_msgs/auv_msgs.h"
#include "auv/common/mission_config.hpp"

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
};

// The figures of metrics.json, accumulated tick by tick. Pure computation.
class Metrics {
 public:
  explicit Metrics(const MissionConfig& mission);
  void add(const TickRecord& t, const TickTiming& timing);
  Summary summary() const;
  // The JSON document (SI units unless the key says otherwise).
  std::string json(bool completed, std::uint64_t skipped_ticks) const;
  std::uint64_t ticks() const { return ticks_; }

 private:
  MissionConfig mission_;
  std::uint64_t ticks_ = 0;
  std::uint64_t failsafe_ticks_ = 0;
  std::uint64_t rows_with_missing_ = 0;
  std::vector<double> rudder_deg_, solve_us_, ratio_, xte2_, offset_;
  std::uint32_t waypoints_reached_ = 0;
  std::vector<double> accept_distance_m_;
  double last_stamp_ = 0;
};

// Percentile by linear interpolation between order statistics (p in [0, 100]); NaN when empty.
double percentile(std::vector<double> v, double p);

class MissionLog {
 public:
  // Creates out_dir/log.csv and out_dir/timing.csv (out_dir must exist).
  MissionLog(const MissionConfig& mission, const std::string& out_dir);
  ~MissionLog();
  MissionLog(const MissionLog&) = delete;
  MissionLog& operator=(const MissionLog&) = delete;
  // Appends a row to each file and flushes, so that a killed run keeps every tick written.
  void write(const TickRecord& t, const TickTiming& timing);
  // Writes metrics.json atomically (called periodically and at the end).
  void write_metrics(bool completed, std::uint64_t skipped_ticks);
  const Metrics& metrics() const { return metrics_; }

  static const char* header();

 private:
  std::string dir_;
  std::FILE* log_ = nullptr;
  std::FILE* timing_ = nullptr;
  Metrics metrics_;
};

}  // namespace auv::recorder

// The live answers of a replay against the recorded ones, tick by tick and bit for bit: each
// field of auv/heading_ref and auv/rudder that log.csv holds, and which of them were missing.
// Pure: two TickRecords of a tick in, the verdict and the report out.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mission_log.hpp"

namespace auv::replay {

// One compared field: how many ticks it differed on, the first, and the largest difference.
struct FieldDifference {
  std::string name;  // the log.csv column: psi_ref_rad, delta_cmd_rad
  std::uint64_t ticks_differing = 0;
  std::optional<std::uint64_t> first_tick;
  double max_abs = 0;  // |live - recorded| (angles wrapped to (-pi, pi]); inf when one side is NaN
  std::uint64_t max_tick = 0;
  std::string recorded_at_max, live_at_max;  // the two values at max_tick, as log.csv writes them
};

class Comparison {
 public:
  Comparison();
  // Tick k: recorded is log.csv's row, live what the replayed guidance and MPC answered (missing
  // bits kMissingRef / kMissingRudder for what never came, the values then NaN as the recorder
  // writes them). The state and contact are the recorded ones on both sides: not compared.
  void add(const recorder::TickRecord& recorded, const recorder::TickRecord& live);
  // The replay ended after `replayed` of `recorded` ticks (fewer: the live guidance completed or
  // aborted the mission earlier, or the replay was stopped).
  void finish(std::uint64_t replayed, std::uint64_t recorded);

  bool identical() const { return !first_divergent_tick() && replayed_ == recorded_; }
  std::optional<std::uint64_t> first_divergent_tick() const { return first_tick_; }
  std::uint64_t ticks_compared() const { return compared_; }
  const std::vector<FieldDifference>& fields() const { return fields_; }
  // "identical (300 ticks)", or the first divergent tick, the fields that differ there, and the
  // largest difference of every field that differs anywhere; several lines.
  std::string report() const;

 private:
  std::vector<FieldDifference> fields_;
  std::optional<std::uint64_t> first_tick_;
  std::vector<std::string> first_fields_;  // the fields that differ at the first divergent tick
  std::uint64_t compared_ = 0, replayed_ = 0, recorded_ = 0;
  bool finished_ = false;
};

// Bit for bit: the same double (NaN equals NaN; 0 and -0 differ, as log.csv's text does).
bool same_bits(double a, double b);

}  // namespace auv::replay

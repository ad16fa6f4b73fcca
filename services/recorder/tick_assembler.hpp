// The recorder's rules at message level, with time as an argument (monotonic seconds): which samples
// make a tick's row, when a row is final, when a tick is given up, what is a discontinuity in the
// flight, and when the flight has ended or stalled. No DDS, no I/O, no clock: unit-tested rule by rule.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "auv/common/mission_config.hpp"
#include "auv_msgs/auv_msgs.h"
#include "mission_log.hpp"

namespace auv::recorder {

// Bits of TickRecord::discontinuity: what is wrong with the flight at this row.
constexpr std::uint32_t kJump = 1;           // the state cannot be reached from the previous one in the ticks between
constexpr std::uint32_t kSourceChanged = 2;  // auv/state comes from another writer from this row on

// One row of the log, ready to write.
struct Row {
  TickRecord record;
  TickTiming timing;  // with rudder_writer: which writer the row's command came from
};

struct AssemblerParams {
  std::uint32_t vehicle_id = 1;
  double sample_period_s = 0.5;
  double grace_s = 1.0;            // how long after the next state a tick still missing samples waits
  std::uint64_t skip_after = 50;   // later complete ticks before an incomplete tick is given up
  double stall_timeout_s = 10;     // no new state for this long (plus a margin): the flight has stalled
  double startup_timeout_s = 30;   // before the first state, this long on top of the stall timeout
  double max_speed_mps = 5;        // over ground: faster than this between two states is a jump
  double max_turn_rate_radps = 1;  // faster heading changes than this are a jump
};
AssemblerParams assembler_params(const MissionConfig& mission, double startup_timeout_s);

class TickAssembler {
 public:
  explicit TickAssembler(const AssemblerParams& p);

  // Samples as they arrive, with the writer they came from (any stable number per writer) and
  // the monotonic time now. Samples of another vehicle are counted and dropped.
  void on_state(const msg::VehicleState& s, std::uint64_t writer, double now_s, std::int64_t now_ns);
  void on_contact(const msg::TargetContact& c);
  void on_ref(const msg::HeadingReference& r);
  // writer: which DDS writer it came from (dds::writer_id). The row shows the command the vehicle
  // side applied (VehicleState.applied_writer of the next tick), whoever else wrote one.
  void on_rudder(const msg::RudderCommand& u, std::int64_t now_ns, std::uint64_t writer = 1);

  // The rows that are final by now, in seq order. Stops after the row marked mission_complete.
  std::vector<Row> take_final_rows(double now_s);
  // Every tick still pending that has a state, as it is (samples that never came flagged missing):
  // the mission is ending early and nothing that could be kept is dropped.
  std::vector<Row> take_remaining_rows();

  // The row marked mission_complete has been taken.
  bool complete() const { return complete_; }
  // Why the flight cannot be recorded on (a tick went back, two sources of state, a stall); empty while fine.
  const std::string& failure() const { return failure_; }
  // Checks the stall rule at now_s; sets failure() when no new state came for too long.
  void check_stall(double now_s);

  std::uint64_t skipped() const { return skipped_; }
  std::uint64_t discontinuities() const { return discontinuities_; }
  std::uint64_t foreign_samples() const { return foreign_; }
  // Ticks given up, announced once each (for the log).
  std::vector<std::uint64_t> take_skipped_announcements();
  // Discontinuities found, one line each (for the log and the events).
  std::vector<std::string> take_discontinuity_notes();
  // The latest state seen (for the progress line).
  std::optional<std::uint64_t> last_seq() const { return last_seq_; }

 private:
  struct Pending {
    std::optional<msg::VehicleState> state;
    std::optional<msg::TargetContact> contact;
    std::optional<msg::HeadingReference> ref;
    // The commands of this tick by writer (a failsafe one replaced by its writer's real answer),
    // with when each came.
    std::map<std::uint64_t, std::pair<msg::RudderCommand, std::int64_t>> rudders;
    TickTiming timing;
    double state_arrival_s = 0;
    std::uint32_t discontinuity = 0;
    bool complete() const { return state && contact && ref && !rudders.empty(); }
    bool any_real_rudder() const {
      for (const auto& [w, r] : rudders)
        if (!r.first.failsafe()) return true;
      return false;
    }
    // Still waiting for something: a sample, or the real answer behind a failsafe command.
    bool provisional() const { return !complete() || !any_real_rudder(); }
  };
  Pending* slot(std::uint64_t seq);
  // applied_by: the writer the next tick's state says applied this tick's command (0: unknown).
  Row make_row(Pending& p, std::uint64_t applied_by) const;
  std::uint64_t applied_by(std::uint64_t seq) const;
  void note_jump(const msg::VehicleState& before, Pending& p);
  void fail(const std::string& why);

  AssemblerParams p_;
  std::map<std::uint64_t, Pending> pending_;
  std::optional<std::uint64_t> next_;    // next seq to write
  std::optional<std::uint64_t> writer_;  // the writer of the states written
  unsigned source_changes_ = 0;
  std::optional<msg::VehicleState> last_written_;
  std::optional<std::uint64_t> last_seq_;
  double started_s_ = -1, last_progress_s_ = -1;
  bool complete_ = false;
  std::string failure_;
  std::uint64_t skipped_ = 0, discontinuities_ = 0, foreign_ = 0;
  std::vector<std::uint64_t> skipped_notes_;
  std::vector<std::string> discontinuity_notes_;
};

}  // namespace auv::recorder

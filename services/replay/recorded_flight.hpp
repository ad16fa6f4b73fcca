// A recorded flight as auv_replay reads it: the rows of a results folder's log.csv (every field of
// the four topics, doubles at 17 significant digits, so each parses back to the very value that
// flew), checked against the mission they are replayed with. Pure: text in, rows or a reason out.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "auv/common/mission_config.hpp"
#include "mission_log.hpp"

namespace auv::replay {

// Why a recording cannot be replayed: names the file (and the line when there is one) and the reason.
class RecordingError : public std::runtime_error {
 public:
  RecordingError(const std::string& file, std::size_t line, const std::string& reason);
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

struct RecordedFlight {
  std::vector<recorder::TickRecord> ticks;  // tick k at index k (seq 0, 1, ... without a gap)
  double sample_period_s = 0;               // from the stamps (0 when there is a single row)
};

// Parses log.csv's text (MissionLog::header() and its rows). vehicle_id goes into every message
// (log.csv has no column for it). file: how the text is named in errors. Throws RecordingError on
// another header, a row of the wrong field count or with a field that is not a number, a torn last
// line (no final newline: the recorder was killed mid-row), a gap or a repeat in seq, no row.
RecordedFlight parse_log_csv(const std::string& text, const std::string& file, std::uint32_t vehicle_id);

// Whether the recording can be replayed with this mission: the same vehicle (recorded_vehicle_id,
// from the recorded mission.yaml), the same sample period (every stamp is seq * T), no more ticks
// than the mission has. "" when it can; else why, naming both sides.
std::string mismatch(const RecordedFlight& flight, std::uint32_t recorded_vehicle_id, const MissionConfig& mission);

// A field of a log.csv row as text, as MissionLog writes it (for the report): "%.17g".
std::string field_text(double v);

}  // namespace auv::replay

#include "recorder_logic.hpp"

#include <cstdio>
#include <vector>

#include "auv/common/angles.hpp"

namespace auv::recorder {

void MissionEnding::finish(Outcome o, const std::string& reason) {
  if (!in_progress()) return;
  outcome_.outcome = o;
  outcome_.reason = reason;
}

void MissionEnding::stopped() {
  finish(Outcome::kAborted, "the recorder was stopped (SIGINT/SIGTERM) before the mission's end");
}

void MissionEnding::on_event(const msg::MissionEvent& e) {
  if (e.severity() == msg::EVENT_ABORT) finish(Outcome::kAborted, e.source().to_string() + ": " + e.text().to_string());
}

void MissionEnding::after_step(const TickAssembler& assembler, const Metrics& metrics) {
  if (!assembler.failure().empty()) finish(Outcome::kAborted, "auv_recorder: " + assembler.failure());
  if (assembler.complete()) {
    const MissionOutcome end = metrics.judge_end();
    finish(end.outcome, end.reason);
  }
}

std::string progress_line(const MissionConfig& mission, const TickRecord& last) {
  const char* format = "\r[%s] tick %llu/%llu  x %8.1f m  y %8.1f m  heading error %6.1f deg  rudder %6.1f deg ";
  const auto seq = static_cast<unsigned long long>(last.state.seq() + 1);
  const auto ticks = static_cast<unsigned long long>(mission.ticks);
  const double heading_error = rad2deg(angle_diff(last.state.psi(), last.ref.psi_ref()));
  const double rudder = rad2deg(last.rudder.delta());
  const int n = std::snprintf(nullptr, 0, format, mission.name.c_str(), seq, ticks, last.state.x(), last.state.y(),
                              heading_error, rudder);
  std::vector<char> buf(static_cast<std::size_t>(n > 0 ? n : 0) + 1);
  std::snprintf(buf.data(), buf.size(), format, mission.name.c_str(), seq, ticks, last.state.x(), last.state.y(),
                heading_error, rudder);
  return buf.data();
}

Counters recorder_counters(const Metrics& metrics, const TickAssembler& assembler,
                           std::uint64_t not_from_this_vehicle) {
  return {{"ticks_written", metrics.ticks()},
          {"ticks_skipped", assembler.skipped()},
          {"discontinuities", assembler.discontinuities()},
          {"foreign_samples", assembler.foreign_samples()},
          {"samples_not_from_this_vehicle", not_from_this_vehicle}};
}

std::string report_refused(const std::string& source, const std::string& writer_program, bool from_self) {
  const std::string shown = source.substr(0, 64);  // a hostile peer's text, bounded
  if (from_self) return source == "auv_recorder" ? "" : "it names " + shown + " but comes from this recorder";
  if (source == "auv_recorder")
    return "it comes from another recorder of this vehicle: a recorder speaks for its own mission only";
  if (source != writer_program)
    return "it names " + shown + " as its source, but its writer announced itself as " + writer_program;
  return "";
}

}  // namespace auv::recorder

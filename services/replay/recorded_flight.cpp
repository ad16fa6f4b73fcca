#include "recorded_flight.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace auv::replay {

RecordingError::RecordingError(const std::string& file, std::size_t line, const std::string& reason)
    : std::runtime_error(file + (line ? ":" + std::to_string(line) : std::string()) + ": " + reason), file_(file) {}

std::string field_text(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

namespace {

constexpr std::size_t kColumns = 32;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = line.find(',', from);
    fields.push_back(line.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
    if (comma == std::string::npos) return fields;
    from = comma + 1;
  }
}

// One row's fields, each read whole or the row rejected with the column's name.
class Row {
 public:
  Row(const std::vector<std::string>& fields, const std::vector<std::string>& names, const std::string& file,
      std::size_t line)
      : fields_(fields), names_(names), file_(file), line_(line) {}
  double real(std::size_t i) const {
    const std::string& f = fields_[i];
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(f.c_str(), &end);
    if (f.empty() || *end != '\0' || errno == ERANGE) fail(i, "a number");
    return v;
  }
  long long integer(std::size_t i) const {
    const std::string& f = fields_[i];
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(f.c_str(), &end, 10);
    if (f.empty() || *end != '\0' || errno == ERANGE) fail(i, "an integer");
    return v;
  }
  std::uint32_t count(std::size_t i) const {
    const long long v = integer(i);
    if (v < 0 || v > 0xffffffffLL) fail(i, "an integer in [0, 2^32)");
    return static_cast<std::uint32_t>(v);
  }
  bool flag(std::size_t i) const {
    const long long v = integer(i);
    if (v != 0 && v != 1) fail(i, "0 or 1");
    return v == 1;
  }

 private:
  [[noreturn]] void fail(std::size_t i, const char* expected) const {
    throw RecordingError(file_, line_, "column " + names_[i] + ": expected " + expected + ", got '" + fields_[i] + "'");
  }
  const std::vector<std::string>& fields_;
  const std::vector<std::string>& names_;
  const std::string& file_;
  std::size_t line_;
};

recorder::TickRecord parse_row(const Row& r, std::uint32_t vehicle_id) {
  recorder::TickRecord t;
  const auto seq = static_cast<std::uint64_t>(r.integer(0));
  const double stamp = r.real(1);
  msg::VehicleState& s = t.state;
  s.vehicle_id(vehicle_id);
  s.seq(seq);
  s.stamp(stamp);
  s.x(r.real(2));
  s.y(r.real(3));
  s.psi(r.real(4));
  s.u(r.real(5));
  s.v(r.real(6));
  s.r(r.real(7));
  s.p(r.real(8));
  s.phi(r.real(9));
  s.rudder(r.real(10));
  s.status(r.count(11));
  const long long applied = r.integer(31);
  s.applied_seq(applied < 0 ? msg::APPLIED_NONE : static_cast<std::uint64_t>(applied));
  s.applied_writer(0);  // not in log.csv (timing.csv has the writer of the logged command)
  msg::TargetContact& c = t.contact;
  c.vehicle_id(vehicle_id);
  c.seq(seq);
  c.stamp(stamp);
  c.x(r.real(12));
  c.y(r.real(13));
  c.valid(r.flag(14));
  c.range(r.real(15));
  c.bearing(r.real(16));
  msg::HeadingReference& h = t.ref;
  h.vehicle_id(vehicle_id);
  h.seq(seq);
  h.stamp(stamp);
  h.psi_ref(r.real(17));
  h.mode(r.count(18));
  h.los_angle(r.real(19));
  h.waypoint_index(static_cast<std::int32_t>(r.integer(20)));
  h.waypoints_reached(r.count(21));
  h.cross_track_error(r.real(22));
  h.mission_complete(r.flag(23));
  msg::RudderCommand& u = t.rudder;
  u.vehicle_id(vehicle_id);
  u.seq(seq);
  u.stamp(stamp);
  u.delta(r.real(24));
  u.solver(r.count(25));
  u.cost(r.real(26));
  u.optimal_cost(r.real(27));
  u.failsafe(r.flag(28));
  t.missing = r.count(29);
  t.discontinuity = r.count(30);
  return t;
}

}  // namespace

RecordedFlight parse_log_csv(const std::string& text, const std::string& file, std::uint32_t vehicle_id) {
  const std::string header = recorder::MissionLog::header();
  const std::size_t header_end = text.find('\n');
  if (text.empty()) throw RecordingError(file, 0, "the file is empty (no header, no row)");
  const std::string first = text.substr(0, header_end);
  if (first != header)
    throw RecordingError(file, 1,
                         "not a log.csv of this version: the header is not MissionLog's (expected '" +
                             header.substr(0, 40) + "...', " + std::to_string(kColumns) + " columns)");
  const std::vector<std::string> names = split(header);
  RecordedFlight flight;
  std::size_t from = header_end == std::string::npos ? text.size() : header_end + 1;
  std::size_t line = 1;
  while (from < text.size()) {
    ++line;
    const std::size_t end = text.find('\n', from);
    if (end == std::string::npos)
      throw RecordingError(file, line,
                           "the last line is torn (no newline at its end: the recording was cut mid-row); "
                           "replay a copy without it, or the whole flight");
    const std::vector<std::string> fields = split(text.substr(from, end - from));
    from = end + 1;
    if (fields.size() != kColumns)
      throw RecordingError(
          file, line,
          "a row of " + std::to_string(fields.size()) + " fields, the header has " + std::to_string(kColumns));
    recorder::TickRecord t = parse_row(Row(fields, names, file, line), vehicle_id);
    if (t.state.seq() != flight.ticks.size())
      throw RecordingError(file, line,
                           "seq " + std::to_string(t.state.seq()) + " where tick " +
                               std::to_string(flight.ticks.size()) +
                               " was due (a replay needs every tick from 0, in order, once)");
    flight.ticks.push_back(std::move(t));
  }
  if (flight.ticks.empty()) throw RecordingError(file, 0, "no row after the header: nothing was recorded");
  if (flight.ticks.size() > 1) flight.sample_period_s = flight.ticks[1].state.stamp();
  return flight;
}

std::string mismatch(const RecordedFlight& flight, std::uint32_t recorded_vehicle_id, const MissionConfig& mission) {
  if (recorded_vehicle_id != mission.vehicle_id)
    return "the recording is of vehicle " + std::to_string(recorded_vehicle_id) + ", the mission (" + mission.file +
           ") flies vehicle " + std::to_string(mission.vehicle_id) + " (mission.vehicle_id)";
  for (const recorder::TickRecord& t : flight.ticks) {
    const double due = static_cast<double>(t.state.seq()) * mission.sample_period_s;
    // The stamps were written as seq * T at 17 digits: exact, for the same T.
    if (t.state.stamp() != due)
      return "tick " + std::to_string(t.state.seq()) + " is stamped " + field_text(t.state.stamp()) +
             " s in log.csv, which is not seq * mission.sample_period_s = " + field_text(due) + " s of " +
             mission.file + ": recorded at another sample period";
  }
  if (flight.ticks.size() > mission.ticks)
    return "the recording has " + std::to_string(flight.ticks.size()) + " ticks, the mission (" + mission.file +
           ") at most " + std::to_string(mission.ticks) + " (mission.ticks)";
  return "";
}

}  // namespace auv::replay

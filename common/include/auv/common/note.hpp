// What a rule decided that a person must hear, as plain data: a warning (a fault seen and handled)
// or an abort (the mission cannot go on). The pure logic of a process returns notes; its node says
// them on auv/event (Health::say), and auv_sim writes them to events.csv, so both tell the same.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace auv {

struct Note {
  enum class Kind { kWarning, kAbort };
  Kind kind = Kind::kWarning;
  std::uint64_t seq = 0;  // the tick it concerns
  std::string code;       // events.csv code: "stall", "missed", "vehicle_missing"
  std::string text;       // for a person
  bool abort() const { return kind == Kind::kAbort; }
};
using Notes = std::vector<Note>;

// A process's counters as it publishes them on auv/counters: name and value, in a fixed order.
using Counters = std::vector<std::pair<std::string, std::uint64_t>>;

inline Note warning_note(std::uint64_t seq, std::string code, std::string text) {
  return {Note::Kind::kWarning, seq, std::move(code), std::move(text)};
}
inline Note abort_note(std::uint64_t seq, std::string code, std::string text) {
  return {Note::Kind::kAbort, seq, std::move(code), std::move(text)};
}

}  // namespace auv

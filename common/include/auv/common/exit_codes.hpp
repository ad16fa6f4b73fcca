// The exit codes of every program of the project, one list: what each number means, and the table
// --help prints its "Exit codes:" block from (ProgramInfo::exit_codes names the ones a program uses).
// scripts/run_mission.sh and run_fleet.sh pass the recorder's codes through unchanged.
#pragma once

#include <array>

namespace auv {

constexpr int kExitOk = 0;           // done: stopped, printed, or the mission's goal reached
constexpr int kExitFailure = 1;      // failure: an exception, a DDS or I/O error
constexpr int kExitUsage = 2;        // bad command line or bad configuration
constexpr int kExitConfigError = 2;  // the configuration rejected, before any DDS entity exists
constexpr int kExitTickLimit = 3;    // flown to the end without reaching the goal (tick limit, goal missed)
constexpr int kExitAborted = 4;      // aborted the mission (the reason on auv/event and in metrics.json)
constexpr int kExitRefused = 5;      // refused to start: another process serves this vehicle already
constexpr int kExitDifferent = 6;    // compared and found different (auv_replay: not the recorded answers)

struct ExitCodeMeaning {
  int code;
  const char* name;     // the constant's name without kExit: "Ok"
  const char* meaning;  // one line
};

// Every code above once (kExitConfigError is kExitUsage), in increasing order.
constexpr std::array<ExitCodeMeaning, 7> kExitCodes{{
    {kExitOk, "Ok", "ok: stopped, done or the mission's goal reached"},
    {kExitFailure, "Failure", "failure"},
    {kExitUsage, "Usage", "bad command line or configuration"},
    {kExitTickLimit, "TickLimit", "flown to the end without reaching the goal (tick limit, goal missed)"},
    {kExitAborted, "Aborted", "aborted the mission"},
    {kExitRefused, "Refused", "refused to start: another process serves this vehicle"},
    {kExitDifferent, "Different", "compared and found different"},
}};

// The meaning of a code in the table; nullptr for a code that is not in it.
constexpr const char* exit_code_meaning(int code) {
  for (const auto& e : kExitCodes)
    if (e.code == code) return e.meaning;
  return nullptr;
}

}  // namespace auv

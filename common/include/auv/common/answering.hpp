// Rules guidance and the MPC share when they answer a vehicle side's ticks, pure (notes out, time
// in as an argument) so that auv_sim runs them too.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "auv/common/note.hpp"

namespace auv {

// A state sample behind the tick already answered belongs to a second flight of this vehicle (a
// vehicle side flying from tick 0 again): guidance and the MPC do not answer it, count it, and say
// so once.
class StateWentBack {
 public:
  // True (counted, the first one said in notes) when state_seq lies behind the tick answered.
  bool check(std::uint64_t state_seq, std::optional<std::uint64_t> answered_seq, Notes& notes) {
    if (!answered_seq || state_seq + 1 >= *answered_seq) return false;
    if (count_++ == 0)
      notes.push_back(warning_note(state_seq, "state_went_back",
                                   "auv/state went back from tick " + std::to_string(*answered_seq) + " to tick " +
                                       std::to_string(state_seq) + " (another flight of this vehicle?): not answered"));
    return true;
  }
  std::uint64_t count() const { return count_; }

 private:
  std::uint64_t count_ = 0;
};

// A sample a rule cannot use, said: "rejected a state sample of tick 12: psi is NaN".
inline Note rejected_note(std::uint64_t seq, std::string code, const std::string& what, const std::string& why) {
  return warning_note(seq, std::move(code), "rejected " + what + " of tick " + std::to_string(seq) + ": " + why);
}

// When a step's counters go out besides the periodic ones (Health::Counting): at once (the mission
// may be ending), or as the flight's final figures.
enum class CountersDue { kPeriodic, kNow, kFinal };

}  // namespace auv

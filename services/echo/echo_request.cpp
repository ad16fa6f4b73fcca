#include "echo_request.hpp"

#include <algorithm>
#include <iterator>

namespace auv::echo {

namespace {
const char* const kTopics[] = {"auv/state", "auv/target", "auv/heading_ref", "auv/rudder", "auv/event", "auv/counters"};
}  // namespace

bool known_topic(const std::string& topic) {
  return std::find(std::begin(kTopics), std::end(kTopics), topic) != std::end(kTopics);
}

std::string unknown_topic_text(const std::string& topic) {
  return "unknown topic '" + topic + "' (auv/state, auv/target, auv/heading_ref, auv/rudder, auv/event, auv/counters)";
}

std::optional<std::string> shortfall(long printed, long count, const std::string& topic, bool stopped, long timeout_s) {
  if (!count || printed >= count) return std::nullopt;
  return std::to_string(printed) + " of " + std::to_string(count) + " samples of " + topic + " in " +
         (stopped ? "the time before the stop" : std::to_string(timeout_s) + " s");
}

}  // namespace auv::echo

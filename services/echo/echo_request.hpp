// What auv_echo TOPIC is asked for and whether it got it, as plain rules (no DDS): the topics it
// knows, and the line that says a --count was not reached (then it exits 1).
#pragma once

#include <optional>
#include <string>

namespace auv::echo {

// One of the six topics of the loop.
bool known_topic(const std::string& topic);
// The usage error for a topic not known, listing those that are.
std::string unknown_topic_text(const std::string& topic);

// "3 of 5 samples of auv/state in 2 s" when --count N was given and fewer were printed, before the
// --timeout (timeout_s) or a stop; nullopt when the count was reached or none was asked for.
std::optional<std::string> shortfall(long printed, long count, const std::string& topic, bool stopped, long timeout_s);

}  // namespace auv::echo

// auv_echo TOPIC: one reader of the topic named on the command line, its type chosen at run time
// from the name, and each sample printed as it is taken (sample_format.hpp: text or JSON lines).
#pragma once

#include <memory>
#include <string>

#include "auv/common/dds.hpp"
#include "auv/common/tool.hpp"

namespace auv::echo {

class TopicEcho {
 public:
  virtual ~TopicEcho() = default;
  // Prints what has arrived, at most max samples (0: no limit); returns how many were printed.
  virtual long drain(const ToolSetup& setup, bool json, long max) = 0;
};

// A reader of the topic with the participant profile's QoS (empty: the one the recorder or the
// health readers use for it); nullptr for a topic not known.
std::unique_ptr<TopicEcho> echo_for(const std::string& topic, dds::Participant& p, dds::Signal& s,
                                    const std::string& profile);

}  // namespace auv::echo

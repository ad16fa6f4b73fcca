// What auv_echo is asked for (echo_request.hpp): the topics it knows, and the line of a --count
// not reached.
#include <gtest/gtest.h>

#include "echo_request.hpp"

using namespace auv::echo;

TEST(EchoRequest, KnowsTheSixTopicsOfTheLoop) {
  for (const char* t : {"auv/state", "auv/target", "auv/heading_ref", "auv/rudder", "auv/event", "auv/counters"})
    EXPECT_TRUE(known_topic(t)) << t;
  EXPECT_FALSE(known_topic("auv/states"));
  EXPECT_FALSE(known_topic(""));
  EXPECT_EQ(unknown_topic_text("x"),
            "unknown topic 'x' (auv/state, auv/target, auv/heading_ref, auv/rudder, auv/event, auv/counters)");
}

TEST(EchoRequest, ACountNotReachedIsSaidWithWhatEndedTheWait) {
  EXPECT_FALSE(shortfall(0, 0, "auv/state", false, 0));  // no count asked for
  EXPECT_FALSE(shortfall(5, 5, "auv/state", false, 2));
  EXPECT_EQ(shortfall(3, 5, "auv/state", false, 2).value_or(""), "3 of 5 samples of auv/state in 2 s");
  EXPECT_EQ(shortfall(0, 1, "auv/event", true, 0).value_or(""),
            "0 of 1 samples of auv/event in the time before the stop");
}

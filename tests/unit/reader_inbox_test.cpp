// A reader takes every sample from DDS as it arrives and keeps it per writer: a writer that floods
// the reader fills only its own queue, never pushing another writer's sample out (one KEEP_LAST
// history of depth 8 per instance did: more than 7 forged samples per tick cost real commands).
// Real participants on a DDS domain of this test's own.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "auv/common/dds.hpp"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr int kDomain = 228;  // liveliness_test 230, node_lifetime_test 231; integration tests 60..199

auv::dds::DdsOptions options() {
  auv::dds::DdsOptions o;
  o.domain_id = kDomain;
  o.qos_file = auv::dds::default_qos_file();
  // ctest runs each test as a process of its own, in parallel: a partition of its own keeps it from
  // matching the other's writers.
  o.partition = "inbox_test_" + std::to_string(getpid());
  return o;
}

auv::msg::RudderCommand command(std::uint64_t seq) {
  auv::msg::RudderCommand u;
  u.vehicle_id(1);
  u.seq(seq);
  return u;
}

}  // namespace

TEST(ReaderInbox, AFloodingWriterCannotPushAnotherWritersSampleOut) {
  auv::dds::Participant flooder(options(), "inbox_flooder");
  auv::dds::Participant mpc(options(), "inbox_mpc");
  auv::dds::Participant plant(options(), "inbox_plant");
  auv::dds::Signal signal;
  auv::dds::Reader<auv::msg::RudderCommand> reader(plant, signal);  // the plant's: depth 8
  auv::dds::Writer<auv::msg::RudderCommand> forged(flooder);
  auv::dds::Writer<auv::msg::RudderCommand> real(mpc);
  ASSERT_TRUE(forged.wait_for_readers(1, 10s));
  ASSERT_TRUE(real.wait_for_readers(1, 10s));
  for (const auto until = Clock::now() + 10s; reader.matched() < 2 && Clock::now() < until;)
    std::this_thread::sleep_for(10ms);
  ASSERT_EQ(reader.matched(), 2) << "the reader did not match both writers";

  // The reader's process is busy meanwhile: nothing is taken until the flood is over.
  for (std::uint64_t k = 0; k < 200; ++k) ASSERT_TRUE(forged.write(command(1000 + k)));
  ASSERT_TRUE(real.write(command(7)));
  for (std::uint64_t k = 200; k < 400; ++k) ASSERT_TRUE(forged.write(command(1000 + k)));
  ASSERT_TRUE(forged.wait_for_acknowledgments(10s));
  ASSERT_TRUE(real.wait_for_acknowledgments(10s));

  bool real_one = false;
  std::uint64_t forged_taken = 0;
  while (auto s = reader.take_sample()) {
    if (s->msg.seq() == 7) real_one = true;
    else ++forged_taken;
  }
  EXPECT_TRUE(real_one) << "the real writer's sample was pushed out by the flood";
  EXPECT_GT(reader.overflowed(), 0u);  // the flood's own oldest samples gave way, counted
  EXPECT_LE(forged_taken, 8u);         // at most the reader's depth of each writer
}

TEST(ReaderInbox, AHistoryDeliveredWhileTheReaderIsCreatedIsKept) {
  // A transient-local writer's history can reach the listener before create_datareader returns
  // (within it, for a writer of the same participant): the listener must take from the reader
  // Fast DDS hands it, not from one the Reader has not stored yet.
  auv::dds::Participant node(options(), "inbox_history");
  auv::dds::Writer<auv::msg::MissionEvent> events(node);
  auv::msg::MissionEvent e;
  e.vehicle_id(1);
  e.seq(3);
  ASSERT_TRUE(events.write(e));
  for (int k = 0; k < 20; ++k) {
    auv::dds::Signal signal;
    auv::dds::Reader<auv::msg::MissionEvent> reader(node, signal);
    std::optional<auv::msg::MissionEvent> got;
    for (const auto until = Clock::now() + 5s; !got && Clock::now() < until; std::this_thread::sleep_for(5ms))
      got = reader.take();
    ASSERT_TRUE(got) << "reader " << k << " did not get the writer's history";
    EXPECT_EQ(got->seq(), 3u);
  }
}

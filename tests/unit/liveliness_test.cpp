// The state and rudder writers' liveliness (MANUAL_BY_TOPIC, 1 s lease in config/qos/auv_qos.xml):
// asserted by the samples themselves while the writer writes, and by dds::LivelinessKeeper only
// while it is idle, so a live process's writer never counts as gone and a 2 Hz writer sends no
// liveliness traffic of its own. Real participants on a DDS domain of this test's own.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "auv/common/dds.hpp"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr int kDomain = 230;  // no integration test uses it (they use 60..199), node_lifetime_test 231

auv::dds::DdsOptions options() {
  auv::dds::DdsOptions o;
  o.domain_id = kDomain;
  o.qos_file = auv::dds::default_qos_file();
  return o;
}

template <typename F>
bool wait_for(F&& done, std::chrono::milliseconds timeout) {
  const auto until = Clock::now() + timeout;
  while (!done()) {
    if (Clock::now() > until) return false;
    std::this_thread::sleep_for(10ms);
  }
  return true;
}

}  // namespace

TEST(Liveliness, AnIdleWriterIsKeptAliveAndAWritingOneAssertsByItsSamples) {
  auv::dds::Participant sender(options(), "liveliness_sender");
  auv::dds::Participant receiver(options(), "liveliness_receiver");
  auv::dds::Signal signal;
  auv::dds::Reader<auv::msg::VehicleState> reader(receiver, signal);
  auv::dds::Writer<auv::msg::VehicleState> writer(sender);
  ASSERT_TRUE(writer.wait_for_readers(1, 10s));

  auv::msg::VehicleState s;
  s.seq(0);
  ASSERT_TRUE(writer.write(s));
  std::optional<std::uint64_t> id;
  ASSERT_TRUE(wait_for(
      [&] {
        if (auto got = reader.take_sample()) id = auv::dds::writer_id(got->writer);
        return id && reader.writer_live(*id);
      },
      10s))
      << "the first sample did not arrive, or its writer is not alive";

  // Idle for 2.5 lease durations: the keeper asserts every 0.55 s, the writer stays alive throughout.
  const std::uint64_t before_idle = writer.liveliness_assertions();
  for (const auto until = Clock::now() + 2500ms; Clock::now() < until; std::this_thread::sleep_for(20ms))
    ASSERT_TRUE(reader.writer_live(*id)) << "an idle writer's liveliness was lost";
  EXPECT_GE(writer.liveliness_assertions() - before_idle, 3u);

  // Writing every 0.2 s (faster than 0.55 s): the samples assert, the keeper sends nothing.
  const std::uint64_t before_writing = writer.liveliness_assertions();
  for (int k = 1; k <= 12; ++k) {
    s.seq(k);
    ASSERT_TRUE(writer.write(s));
    std::this_thread::sleep_for(200ms);
    ASSERT_TRUE(reader.writer_live(*id)) << "a writing writer's liveliness was lost at sample " << k;
  }
  EXPECT_EQ(writer.liveliness_assertions(), before_writing);
}

// What auv::Health puts on auv/counters, read back by a reader as the recorder's, on a DDS domain
// of this test's own: a process's final figures stay marked final, so a once-a-second publication
// after them cannot make the recorder wait for figures that already came.
#include <gtest/gtest.h>

#include <chrono>
#include <optional>

#include "auv/common/dds.hpp"
#include "auv/common/health.hpp"

namespace {

using namespace std::chrono_literals;
using Counting = auv::Health::Counting;

constexpr int kDomain = 106;  // no other test uses it (see the domains in tests/integration/CMakeLists.txt)

auv::dds::DdsOptions options() {
  auv::dds::DdsOptions o;
  o.domain_id = kDomain;
  o.qos_file = auv::dds::default_qos_file();
  return o;
}

// The next counters sample of tick seq, waited for at most 10 s.
std::optional<auv::msg::ProcessCounters> counters_of_tick(auv::dds::Reader<auv::msg::ProcessCounters>& reader,
                                                          auv::dds::Signal& signal, std::uint64_t seq) {
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (std::chrono::steady_clock::now() < until) {
    while (auto s = reader.take_sample())
      if (s->msg.seq() == seq) return s->msg;
    signal.wait_until(std::min(until, std::chrono::steady_clock::now() + 50ms));
  }
  return std::nullopt;
}

TEST(Health, FinalFiguresStayFinal) {
  auv::dds::Participant participant(options(), "health_test");
  auv::dds::Signal signal;
  auv::dds::Reader<auv::msg::ProcessCounters> reader(participant, signal);
  auv::Health health(participant, "auv_guidance", 1, 0.5);
  const auv::Health::Counters figures{{"rejected", 3}};

  health.publish_counters(1, figures, Counting::kNow);
  auto s = counters_of_tick(reader, signal, 1);
  ASSERT_TRUE(s) << "no counters of tick 1 within 10 s";
  EXPECT_FALSE(s->final_figures());
  EXPECT_EQ(s->source().to_string(), "auv_guidance");
  ASSERT_EQ(s->counters().size(), 1u);
  EXPECT_EQ(s->counters()[0].value(), 3u);

  health.publish_counters(2, figures, Counting::kFinal);
  s = counters_of_tick(reader, signal, 2);
  ASSERT_TRUE(s) << "no counters of tick 2 within 10 s";
  EXPECT_TRUE(s->final_figures());

  health.publish_counters(3, figures, Counting::kNow);  // e.g. after the mission, a late rejection
  s = counters_of_tick(reader, signal, 3);
  ASSERT_TRUE(s) << "no counters of tick 3 within 10 s";
  EXPECT_TRUE(s->final_figures()) << "what follows the final figures is final too";
}

}  // namespace

#include "topic_echo.hpp"

#include <cstdio>

#include "sample_format.hpp"

namespace auv::echo {

namespace {

template <typename Msg>
class TypedEcho : public TopicEcho {
 public:
  TypedEcho(dds::Participant& p, dds::Signal& s, const std::string& profile)
      : reader_(p, s, profile), type_(typename dds::TopicTraits<Msg>::PubSubType().getName()) {}
  long drain(const ToolSetup& setup, bool json, long max) override {
    long n = 0;
    while (max == 0 || n < max) {
      auto m = reader_.take();
      if (!m) break;
      if (!setup.wants(m->vehicle_id())) continue;
      const auto f = fields(*m);
      const char* topic = dds::TopicTraits<Msg>::kName;
      std::printf("%s\n", (json ? to_json(topic, type_, f) : to_text(topic, f)).c_str());
      ++n;
    }
    if (n) std::fflush(stdout);
    return n;
  }

 private:
  dds::Reader<Msg> reader_;
  std::string type_;
};

template <typename Msg>
std::unique_ptr<TopicEcho> make(dds::Participant& p, dds::Signal& s, const std::string& profile,
                                const char* default_profile) {
  return std::make_unique<TypedEcho<Msg>>(p, s, profile.empty() ? default_profile : profile);
}

}  // namespace

std::unique_ptr<TopicEcho> echo_for(const std::string& topic, dds::Participant& p, dds::Signal& s,
                                    const std::string& profile) {
  using namespace msg;
  using dds::TopicTraits;
  if (topic == TopicTraits<VehicleState>::kName) return make<VehicleState>(p, s, profile, "recorder_reader");
  if (topic == TopicTraits<TargetContact>::kName) return make<TargetContact>(p, s, profile, "recorder_reader");
  if (topic == TopicTraits<HeadingReference>::kName) return make<HeadingReference>(p, s, profile, "recorder_reader");
  if (topic == TopicTraits<RudderCommand>::kName) return make<RudderCommand>(p, s, profile, "recorder_reader");
  if (topic == TopicTraits<MissionEvent>::kName) return make<MissionEvent>(p, s, profile, "event_reader");
  if (topic == TopicTraits<ProcessCounters>::kName) return make<ProcessCounters>(p, s, profile, "counters_reader");
  return nullptr;
}

}  // namespace auv::echo

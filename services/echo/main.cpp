// auv_echo: prints the samples of one topic as they arrive (as `ros2 topic echo` does), or lists what
// is on the domain (--list). A reader only: it writes nothing, and announces itself as auv_echo
// (never a vehicle side, never counted as serving a vehicle).
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "auv/common/runtime.hpp"
#include "auv/common/tool.hpp"
#include "endpoint_match.hpp"
#include "sample_format.hpp"
#include "echo_info.hpp"

namespace {

using Clock = std::chrono::steady_clock;
namespace echo = auv::echo;

// Reads one topic and prints each sample; the type is chosen at run time from the topic name.
class TopicEcho {
 public:
  virtual ~TopicEcho() = default;
  // Prints what has arrived, at most max samples (0: no limit); returns how many were printed.
  virtual long drain(const auv::ToolSetup& setup, bool json, long max) = 0;
};

template <typename Msg>
class TypedEcho : public TopicEcho {
 public:
  TypedEcho(auv::dds::Participant& p, auv::dds::Signal& s, const std::string& profile)
      : reader_(p, s, profile), type_(typename auv::dds::TopicTraits<Msg>::PubSubType().getName()) {}
  long drain(const auv::ToolSetup& setup, bool json, long max) override {
    long n = 0;
    while (max == 0 || n < max) {
      auto m = reader_.take();
      if (!m) break;
      if (!setup.wants(m->vehicle_id())) continue;
      const auto f = echo::fields(*m);
      const char* topic = auv::dds::TopicTraits<Msg>::kName;
      std::printf("%s\n", (json ? echo::to_json(topic, type_, f) : echo::to_text(topic, f)).c_str());
      ++n;
    }
    if (n) std::fflush(stdout);
    return n;
  }

 private:
  auv::dds::Reader<Msg> reader_;
  std::string type_;
};

template <typename Msg>
std::unique_ptr<TopicEcho> make(auv::dds::Participant& p, auv::dds::Signal& s, const std::string& profile,
                                const char* default_profile) {
  return std::make_unique<TypedEcho<Msg>>(p, s, profile.empty() ? default_profile : profile);
}

std::unique_ptr<TopicEcho> echo_for(const std::string& topic, auv::dds::Participant& p, auv::dds::Signal& s,
                                    const std::string& profile) {
  using namespace auv::msg;
  using auv::dds::TopicTraits;
  if (topic == TopicTraits<VehicleState>::kName) return make<VehicleState>(p, s, profile, "recorder_reader");
  if (topic == TopicTraits<TargetContact>::kName) return make<TargetContact>(p, s, profile, "recorder_reader");
  if (topic == TopicTraits<HeadingReference>::kName) return make<HeadingReference>(p, s, profile, "recorder_reader");
  if (topic == TopicTraits<RudderCommand>::kName) return make<RudderCommand>(p, s, profile, "recorder_reader");
  if (topic == TopicTraits<MissionEvent>::kName) return make<MissionEvent>(p, s, profile, "event_reader");
  if (topic == TopicTraits<ProcessCounters>::kName) return make<ProcessCounters>(p, s, profile, "counters_reader");
  return nullptr;
}

// --- --list: what discovery announces ---

double seconds(const eprosima::fastrtps::Duration_t& d) {
  if (d == eprosima::fastrtps::c_TimeInfinite) return echo::kInfinite;
  return static_cast<double>(d.seconds) + 1e-9 * static_cast<double>(d.nanosec);
}

std::string hex(const unsigned char* v, std::size_t n) {
  std::string s;
  char b[3];
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(b, sizeof b, "%02x", v[i]);
    s += b;
  }
  return s;
}

template <typename Qos>
echo::EndpointQos qos_of(const Qos& q) {
  echo::EndpointQos e;
  e.reliable = q.m_reliability.kind == eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS;
  e.durability = static_cast<echo::Durability>(static_cast<int>(q.m_durability.kind));
  e.deadline_s = seconds(q.m_deadline.period);
  e.liveliness = static_cast<echo::Liveliness>(static_cast<int>(q.m_liveliness.kind));
  e.liveliness_lease_s = seconds(q.m_liveliness.lease_duration);
  e.exclusive_ownership = q.m_ownership.kind == eprosima::fastdds::dds::EXCLUSIVE_OWNERSHIP_QOS;
  for (const auto& name : q.m_partition.names()) e.partitions.push_back(name);
  return e;
}

class Discovered : public auv::dds::EndpointObserver {
 public:
  void on_writer(const eprosima::fastrtps::rtps::WriterDiscoveryInfo& info) override {
    using S = eprosima::fastrtps::rtps::WriterDiscoveryInfo;
    add(info.info.guid(), info.info.topicName().to_string(), info.info.typeName().to_string(), qos_of(info.info.m_qos),
        true, info.status == S::REMOVED_WRITER);
  }
  void on_reader(const eprosima::fastrtps::rtps::ReaderDiscoveryInfo& info) override {
    using S = eprosima::fastrtps::rtps::ReaderDiscoveryInfo;
    add(info.info.guid(), info.info.topicName().to_string(), info.info.typeName().to_string(), qos_of(info.info.m_qos),
        false, info.status == S::REMOVED_READER);
  }
  std::vector<echo::Endpoint> endpoints() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<echo::Endpoint> out;
    for (const auto& [k, e] : endpoints_) out.push_back(e);
    return out;
  }

 private:
  void add(const eprosima::fastrtps::rtps::GUID_t& guid, std::string topic, std::string type, echo::EndpointQos qos,
           bool writer, bool removed) {
    echo::Endpoint e;
    e.writer = writer;
    e.participant = hex(guid.guidPrefix.value, eprosima::fastrtps::rtps::GuidPrefix_t::size);
    e.guid = e.participant + "|" + hex(guid.entityId.value, 4);
    e.topic = std::move(topic);
    e.type = std::move(type);
    e.qos = std::move(qos);
    std::lock_guard<std::mutex> lock(mutex_);
    if (removed)
      endpoints_.erase(e.guid);
    else
      endpoints_[e.guid] = e;
  }
  mutable std::mutex mutex_;
  std::map<std::string, echo::Endpoint> endpoints_;
};

int list(auv::ToolSetup& setup, const auv::CommandLine& cli, const std::string& program) {
  const long wait_ms = static_cast<long>(1000 * cli.integer_or("wait", 2, 0, 3600));
  Discovered discovered;
  setup.dds.endpoint_observer = &discovered;
  auv::dds::Participant participant(setup.dds, program);
  const auto until = Clock::now() + std::chrono::milliseconds(wait_ms);
  while (Clock::now() < until && !auv::stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::map<std::string, echo::ParticipantInfo> participants;
  for (const auto& [prefix, peer] : participant.peers()) participants[prefix] = {peer.name, peer.user_data};
  const std::string filter = setup.vehicle ? setup.dds.partition : "";
  if (cli.flag("json")) {
    std::printf("%s\n", echo::list_json(discovered.endpoints(), participants, filter).c_str());
  } else {
    std::printf("DDS domain %d, after %.1f s of discovery, participant profile %s\n", setup.dds.domain_id,
                1e-3 * static_cast<double>(wait_ms), setup.dds.participant_profile.c_str());
    std::printf("%s", echo::list_text(discovered.endpoints(), participants, filter).c_str());
  }
  std::fflush(stdout);
  return auv::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = auv::echo_info();
  const auv::CommandLine cli(info, argc, argv, 0, 1);
  auv::ToolSetup setup = auv::setup_tool(cli, info.name);
  const bool listing = cli.flag("list");
  if (listing == (cli.positional().size() == 1))
    cli.usage_error(listing ? "--list takes no TOPIC" : "a TOPIC is required (or --list)");
  const long count = cli.integer_or("count", 0, 1, 1L << 40);
  const long timeout_s = cli.integer_or("timeout", 0, 1, 1L << 30);
  auv::install_stop_handlers();
  try {
    if (listing) return list(setup, cli, info.name);
    const std::string topic = cli.positional()[0];
    static const char* const kTopics[] = {"auv/state", "auv/target", "auv/heading_ref", "auv/rudder", "auv/event",
                                          "auv/counters"};
    if (std::find(std::begin(kTopics), std::end(kTopics), topic) == std::end(kTopics))
      cli.usage_error("unknown topic '" + topic +
                      "' (auv/state, auv/target, auv/heading_ref, auv/rudder, auv/event, auv/counters)");
    auv::dds::Participant participant(setup.dds, info.name);
    auv::dds::Signal signal;
    const std::unique_ptr<TopicEcho> echo = echo_for(topic, participant, signal, cli.value_or("profile", ""));
    if (!echo) throw std::logic_error("no reader for " + topic);
    const bool json = cli.flag("json");
    const auto until = timeout_s ? Clock::now() + std::chrono::seconds(timeout_s) : Clock::time_point::max();
    long printed = 0;
    while (!auv::stop_requested() && (count == 0 || printed < count) && Clock::now() < until) {
      signal.wait_until(std::min(until, Clock::now() + std::chrono::milliseconds(100)));
      printed += echo->drain(setup, json, count ? count - printed : 0);
    }
    if (count && printed < count) {
      std::cerr << "auv_echo: " << printed << " of " << count << " samples of " << topic << " in "
                << (auv::stop_requested() ? "the time before the stop" : std::to_string(timeout_s) + " s") << std::endl;
      return auv::kExitFailure;
    }
    return auv::kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "auv_echo: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

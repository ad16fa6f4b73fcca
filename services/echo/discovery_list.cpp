#include "discovery_list.hpp"

#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "auv/common/dds.hpp"
#include "auv/common/runtime.hpp"
#include "endpoint_match.hpp"

namespace auv::echo {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(const eprosima::fastrtps::Duration_t& d) {
  if (d == eprosima::fastrtps::c_TimeInfinite) return kInfinite;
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
EndpointQos qos_of(const Qos& q) {
  EndpointQos e;
  e.reliable = q.m_reliability.kind == eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS;
  e.durability = static_cast<Durability>(static_cast<int>(q.m_durability.kind));
  e.deadline_s = seconds(q.m_deadline.period);
  e.liveliness = static_cast<Liveliness>(static_cast<int>(q.m_liveliness.kind));
  e.liveliness_lease_s = seconds(q.m_liveliness.lease_duration);
  e.exclusive_ownership = q.m_ownership.kind == eprosima::fastdds::dds::EXCLUSIVE_OWNERSHIP_QOS;
  for (const auto& name : q.m_partition.names()) e.partitions.push_back(name);
  return e;
}

// The endpoints discovery has announced and not removed, by GUID (called from the DDS threads).
class Discovered : public dds::EndpointObserver {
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
  std::vector<Endpoint> endpoints() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Endpoint> out;
    for (const auto& [k, e] : endpoints_) out.push_back(e);
    return out;
  }

 private:
  void add(const eprosima::fastrtps::rtps::GUID_t& guid, std::string topic, std::string type, EndpointQos qos,
           bool writer, bool removed) {
    Endpoint e;
    e.writer = writer;
    e.participant = hex(guid.guidPrefix.value, eprosima::fastrtps::rtps::GuidPrefix_t::size);
    e.guid = e.participant + "|" + hex(guid.entityId.value, 4);
    e.topic = std::move(topic);
    e.type = std::move(type);
    e.qos = std::move(qos);
    std::lock_guard<std::mutex> lock(mutex_);
    if (removed) endpoints_.erase(e.guid);
    else endpoints_[e.guid] = e;
  }
  mutable std::mutex mutex_;
  std::map<std::string, Endpoint> endpoints_;
};

}  // namespace

int list_endpoints(ToolSetup& setup, const CommandLine& cli, const std::string& program) {
  const long wait_ms = static_cast<long>(1000 * cli.integer_or("wait", 2, 0, 3600));
  Discovered discovered;
  setup.dds.endpoint_observer = &discovered;
  dds::Participant participant(setup.dds, program);
  const auto until = Clock::now() + std::chrono::milliseconds(wait_ms);
  while (Clock::now() < until && !stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::map<std::string, ParticipantInfo> participants;
  for (const auto& [prefix, peer] : participant.peers()) participants[prefix] = {peer.name, peer.user_data};
  const std::string filter = setup.vehicle ? setup.dds.partition : "";
  if (cli.flag("json")) {
    std::printf("%s\n", list_json(discovered.endpoints(), participants, filter).c_str());
  } else {
    std::printf("DDS domain %d, after %.1f s of discovery, participant profile %s\n", setup.dds.domain_id,
                1e-3 * static_cast<double>(wait_ms), setup.dds.participant_profile.c_str());
    std::printf("%s", list_text(discovered.endpoints(), participants, filter).c_str());
  }
  std::fflush(stdout);
  return kExitOk;
}

}  // namespace auv::echo

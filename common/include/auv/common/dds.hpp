// Fast DDS plumbing shared by every process: a participant created from a named XML profile, and
// typed writers/readers whose topic name and QoS profile come from one table (TopicTraits).
// Nothing here knows about guidance or control; nodes wire cores to these.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "auv_msgs/auv_msgsPubSubTypes.h"

namespace auv::dds {

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The endpoints other participants announce in discovery (auv_echo --list): topic, type, GUID and
// QoS of each writer and reader, as they come, in Fast DDS's discovery thread. Must outlive the
// Participant it is given to.
class EndpointObserver {
 public:
  virtual ~EndpointObserver() = default;
  virtual void on_writer(const eprosima::fastrtps::rtps::WriterDiscoveryInfo& info) = 0;
  virtual void on_reader(const eprosima::fastrtps::rtps::ReaderDiscoveryInfo& info) = 0;
};

// Where the QoS profiles come from and which domain to join.
struct DdsOptions {
  int domain_id = 0;
  std::string qos_file;  // empty: $FASTRTPS_DEFAULT_PROFILES_FILE, else config/qos/auv_qos.xml
  std::string participant_profile = "auv_participant";
  // DDS-Security credentials (scripts/make_security.sh); empty: no security. The participant's name
  // selects its identity: <dir>/<name>_cert.pem and _key.pem.
  std::string security_dir;
  // The DDS partition of every publisher and subscriber ("vehicle_N"): one vehicle's processes
  // match only each other, whatever else flies on the domain. Empty: the default partition.
  std::string partition;
  // Instead of the partition (for comparison: scripts/bench_fleet.sh --isolation filter): every
  // reader on a content-filtered topic "vehicle_id = <filter_vehicle>", every endpoint in the
  // default partition.
  bool filter_by_vehicle = false;
  std::uint32_t filter_vehicle = 0;
  // Announced to every other participant in discovery (USER_DATA): who this process is, for
  // theirs to tell (see Participant::peers and node.cpp's announcement).
  std::string user_data;
  // Told about every remote writer and reader discovered, changed or removed (null: nobody).
  EndpointObserver* endpoint_observer = nullptr;
  // > 0: the deadline of every endpoint whose QoS profile has one (state, rudder), instead of the
  // profile's: the mission's failsafe::deadline_s, so that it follows the sample period.
  double deadline_s = 0;
  // Set by require_security_off_host: a profile that leaves this host, knowingly without security.
  bool insecure_off_host = false;
};

// Another participant of the domain, as discovery announced it. Under DDS-Security only what its
// certificate proves (Participant::peers): its name is the certificate subject's CN, and its
// USER_DATA counts once it has authenticated and only when the program it announces is that CN.
struct PeerInfo {
  std::string name;       // the participant name: auv_plant, auv_mpc... (DDS-Security: the CN; "" unproven)
  std::string user_data;  // its DdsOptions::user_data ("" under DDS-Security when not believed)
  std::string refused;    // DDS-Security: why its USER_DATA is not believed ("" when it is, or without)
};

// DDS-Security: whether a certificate subject in OpenSSL's one-line form ("/O=.../CN=...", what an
// identity token's dds.cert.sn says) is the one a participant's GUID prefix was made from (PKI-DH:
// a 1 bit, then 47 bits of the SHA-256 of the subject), and the CN of such a subject ("" without).
bool subject_gives_prefix(const std::string& subject, const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);
std::string common_name(const std::string& subject);
// The vehicle a subject is for (its OU=vehicle_N: scripts/make_security.sh --vehicle N), "" for none.
std::string vehicle_of_subject(const std::string& subject);

// The participant a reader or writer handle belongs to (its GUID prefix, in hex).
std::string participant_of(const eprosima::fastdds::dds::InstanceHandle_t& endpoint);
// A number for a writer (a hash of its GUID), the same in every process: VehicleState.applied_writer.
std::uint64_t writer_id(const eprosima::fastdds::dds::InstanceHandle_t& writer);

// The default QoS file of the repository (config/qos/auv_qos.xml).
std::string default_qos_file();

// One topic: its DDS name, generated type support and the profiles its endpoints are made from.
template <typename Msg>
struct TopicTraits;

template <>
struct TopicTraits<auv::msg::VehicleState> {
  using PubSubType = auv::msg::VehicleStatePubSubType;
  static constexpr const char* kName = "auv/state";
  static constexpr const char* kWriterProfile = "state_writer";
  static constexpr const char* kReaderProfile = "state_reader";
};
template <>
struct TopicTraits<auv::msg::TargetContact> {
  using PubSubType = auv::msg::TargetContactPubSubType;
  static constexpr const char* kName = "auv/target";
  static constexpr const char* kWriterProfile = "target_writer";
  static constexpr const char* kReaderProfile = "target_reader";
};
template <>
struct TopicTraits<auv::msg::HeadingReference> {
  using PubSubType = auv::msg::HeadingReferencePubSubType;
  static constexpr const char* kName = "auv/heading_ref";
  static constexpr const char* kWriterProfile = "heading_ref_writer";
  static constexpr const char* kReaderProfile = "heading_ref_reader";
};
template <>
struct TopicTraits<auv::msg::RudderCommand> {
  using PubSubType = auv::msg::RudderCommandPubSubType;
  static constexpr const char* kName = "auv/rudder";
  static constexpr const char* kWriterProfile = "rudder_writer";
  static constexpr const char* kReaderProfile = "rudder_reader";
};

template <>
struct TopicTraits<auv::msg::MissionEvent> {
  using PubSubType = auv::msg::MissionEventPubSubType;
  static constexpr const char* kName = "auv/event";
  static constexpr const char* kWriterProfile = "event_writer";
  static constexpr const char* kReaderProfile = "event_reader";
};
template <>
struct TopicTraits<auv::msg::ProcessCounters> {
  using PubSubType = auv::msg::ProcessCountersPubSubType;
  static constexpr const char* kName = "auv/counters";
  static constexpr const char* kWriterProfile = "counters_writer";
  static constexpr const char* kReaderProfile = "counters_reader";
};

// The registered type name of a topic's type (auv::msg::VehicleState).
template <typename Msg>
std::string type_name() {
  return typename TopicTraits<Msg>::PubSubType().getName();
}

// The serialized payload of m as a Fast DDS writer of its topic puts it on the wire: the generated
// PubSubType's serialize(), the very function the DataWriter calls, so XCDR1 with its 4-byte
// encapsulation header (CDR_LE). A reader gets no access to the received bytes of a non-plain type
// in Fast DDS 2.9 (no loans), and Fast CDR is deterministic, so serializing the taken sample again
// gives the bytes a Fast DDS writer sent; another vendor's writer may differ only in padding.
template <typename Msg>
std::vector<std::uint8_t> wire_payload(const Msg& m) {
  typename TopicTraits<Msg>::PubSubType type;
  void* data = const_cast<Msg*>(&m);  // serialize() only reads it
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(data)());
  if (!type.serialize(data, &payload))
    throw DdsError(std::string("cannot serialize a sample of ") + TopicTraits<Msg>::kName);
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

// Wakes a node's loop when any of its readers has data or a status change (deadline missed...).
class Signal {
 public:
  // A stop request (SIGINT, SIGTERM, request_stop()) notifies it too: a loop waiting on it need
  // not wake to poll for one.
  Signal();
  ~Signal();
  Signal(const Signal&) = delete;
  Signal& operator=(const Signal&) = delete;
  void notify();
  // Returns true when notified since the last wait, false on timeout.
  bool wait_until(std::chrono::steady_clock::time_point deadline);

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool pending_ = false;
  int stop_wake_id_;
};

// The remote endpoints matched with one of ours, kept from the matched-status callbacks (Fast DDS
// 2.9 does not implement get_matched_subscriptions / get_matched_publications).
class MatchedEndpoints {
 public:
  void update(int current_count, int change, const eprosima::fastdds::dds::InstanceHandle_t& last) {
    std::lock_guard<std::mutex> lock(mutex_);
    count_ = current_count;
    if (change > 0) endpoints_[key(last)] = {participant_of(last), true, writer_id(last)};
    if (change < 0) endpoints_.erase(key(last));
  }
  // A matched writer whose liveliness (QoS) was lost or regained.
  void set_alive(const eprosima::fastdds::dds::InstanceHandle_t& h, bool alive) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = endpoints_.find(key(h));
    if (it != endpoints_.end()) it->second.alive = alive;
  }
  // The endpoint with this writer_id is matched and its liveliness not lost.
  bool live(std::uint64_t id) const {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [k, e] : endpoints_)
      if (e.id == id) return e.alive;
    return false;
  }
  // The participant (GUID prefix) of the endpoint with this writer_id ("" when not matched).
  std::string prefix_of(std::uint64_t id) const {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [k, e] : endpoints_)
      if (e.id == id) return e.prefix;
    return "";
  }
  // Matched endpoints whose liveliness is lost, by participant prefix.
  bool alive(const std::string& prefix) const {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [k, e] : endpoints_)
      if (e.prefix == prefix && !e.alive) return false;
    return true;
  }
  int count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }
  // One entry per matched endpoint: the GUID prefix of its participant.
  std::vector<std::string> prefixes() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> out;
    for (const auto& [k, e] : endpoints_) out.push_back(e.prefix);
    return out;
  }

 private:
  struct Endpoint {
    std::string prefix;
    bool alive = true;
    std::uint64_t id = 0;  // writer_id of the endpoint
  };
  static std::string key(const eprosima::fastdds::dds::InstanceHandle_t& h) {
    std::uint64_t v = 0;
    for (int i = 12; i < 16; ++i) v = (v << 8) | h.value[i];
    return participant_of(h) + "/" + std::to_string(v);
  }
  mutable std::mutex mutex_;
  int count_ = 0;
  std::map<std::string, Endpoint> endpoints_;
};

class Participant : private eprosima::fastdds::dds::DomainParticipantListener {
 public:
  Participant(const DdsOptions& options, const std::string& name);
  ~Participant() override;
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // This participant's GUID prefix (hex), as participant_of() gives it for its endpoints.
  const std::string& prefix() const { return prefix_; }
  // An endpoint's deadline from its profile, replaced by DdsOptions::deadline_s when both are set.
  void apply_deadline(eprosima::fastdds::dds::DeadlineQosPolicy& deadline) const {
    if (deadline_s_ > 0 && deadline.period != eprosima::fastrtps::c_TimeInfinite)
      deadline.period = eprosima::fastrtps::Duration_t(deadline_s_);
  }
  // The other participants discovery knows now (they are removed when they leave or their lease
  // expires), by GUID prefix. Under DDS-Security as their certificates prove them (PeerInfo).
  std::map<std::string, PeerInfo> peers() const;
  // DDS-Security: how many discovered peers have not ended their handshake with this one yet
  // (peers() does not take them for anything meanwhile). 0 without security.
  std::size_t awaiting_authentication() const;
  // The name of the participant with that prefix ("" when unknown).
  std::string peer_name(const std::string& prefix) const;

  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }
  // The topic of that name, created (and its type registered) on first use.
  template <typename Msg>
  eprosima::fastdds::dds::Topic* topic() {
    using T = TopicTraits<Msg>;
    return topic_for(T::kName, eprosima::fastdds::dds::TypeSupport(new typename T::PubSubType()));
  }
  // What a reader of that topic reads: the topic, or (filter_by_vehicle) a content-filtered topic
  // on the vehicle_id key.
  template <typename Msg>
  eprosima::fastdds::dds::TopicDescription* reader_topic() {
    eprosima::fastdds::dds::Topic* t = topic<Msg>();
    return filter_ ? filtered(t) : static_cast<eprosima::fastdds::dds::TopicDescription*>(t);
  }

 private:
  eprosima::fastdds::dds::Topic* topic_for(const std::string& name, eprosima::fastdds::dds::TypeSupport type);
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;
#if HAVE_SECURITY
  void onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant*,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;
#endif
  // A peer as discovery announced it and, under DDS-Security, what authentication proved.
  struct Peer {
    eprosima::fastrtps::rtps::GuidPrefix_t guid;
    PeerInfo claimed;            // its participant name and USER_DATA, as announced
    std::string subject;         // its identity token's certificate subject (dds.cert.sn), a claim
    bool authenticated = false;  // the PKI-DH handshake with it succeeded
    PeerInfo shown;              // what peers() gives: claimed, or (DDS-Security) what is proven
  };
  void judge(const std::string& prefix, Peer& peer);  // peer.shown from the rest; says a refused claim
  EndpointObserver* endpoint_observer_ = nullptr;
  double deadline_s_ = 0;
  eprosima::fastdds::dds::TopicDescription* filtered(eprosima::fastdds::dds::Topic* topic);
  bool filter_ = false;
  std::uint32_t filter_vehicle_ = 0;
  std::map<std::string, eprosima::fastdds::dds::ContentFilteredTopic*> filtered_;
  mutable std::mutex peers_mutex_;
  std::map<std::string, Peer> peers_;
  std::map<std::string, bool> authentication_;  // DDS-Security: outcome by prefix, maybe before discovery
  bool secure_ = false;
  std::string name_;
  std::string prefix_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

// A writer's liveliness (QoS kind MANUAL_BY_TOPIC) asserted by its own samples, and by this keeper
// only when it has written none for a while: a 2 Hz writer then costs no liveliness traffic at all,
// where AUTOMATIC liveliness sends a message to every peer participant each announcement period
// whatever the writer does. An idle writer (a process waiting, after its flight) asserts every
// kIdleShare of its lease, so a live process keeps its writers alive and a killed one is known
// within the lease, as with AUTOMATIC. One thread per such writer, woken about once per write.
class LivelinessKeeper {
 public:
  static constexpr double kIdleShare = 0.55;
  LivelinessKeeper(eprosima::fastdds::dds::DataWriter* writer, std::chrono::nanoseconds lease);
  ~LivelinessKeeper();
  LivelinessKeeper(const LivelinessKeeper&) = delete;
  LivelinessKeeper& operator=(const LivelinessKeeper&) = delete;
  void wrote();                                             // a sample went out: that asserted liveliness
  std::uint64_t assertions() const { return assertions_; }  // how often the keeper had to assert

 private:
  void run();
  eprosima::fastdds::dds::DataWriter* writer_;
  std::chrono::nanoseconds idle_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::chrono::steady_clock::time_point last_;
  bool stop_ = false;
  std::atomic<std::uint64_t> assertions_{0};
  std::thread thread_;  // last: starts once everything it uses exists
};

template <typename Msg>
class Writer : private eprosima::fastdds::dds::DataWriterListener {
 public:
  explicit Writer(Participant& p, const std::string& profile = TopicTraits<Msg>::kWriterProfile) : participant_(p) {
    eprosima::fastdds::dds::DataWriterQos qos;
    if (p.publisher()->get_datawriter_qos_from_profile(profile, qos) == ReturnCode_t::RETCODE_OK) {
      p.apply_deadline(qos.deadline());
      writer_ = p.publisher()->create_datawriter(p.topic<Msg>(), qos, this);
    }
    if (!writer_)
      throw DdsError(std::string("cannot create the writer of ") + TopicTraits<Msg>::kName + " from QoS profile '" +
                     profile + "' (is it in the QoS file?)");
    const auto& l = qos.liveliness();
    if (l.kind == eprosima::fastdds::dds::MANUAL_BY_TOPIC_LIVELINESS_QOS &&
        !(l.lease_duration == eprosima::fastrtps::c_TimeInfinite))
      keeper_ = std::make_unique<LivelinessKeeper>(
          writer_, std::chrono::seconds(l.lease_duration.seconds) + std::chrono::nanoseconds(l.lease_duration.nanosec));
  }
  ~Writer() override {
    keeper_.reset();  // before the writer it asserts for
    participant_.publisher()->delete_datawriter(writer_);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  bool write(const Msg& m) {
    const bool ok = writer_->write(const_cast<Msg*>(&m));
    if (ok && keeper_) keeper_->wrote();
    return ok;
  }
  // How often an idle writer had to assert its liveliness (0 without a LivelinessKeeper).
  std::uint64_t liveliness_assertions() const { return keeper_ ? keeper_->assertions() : 0; }
  int matched() const { return matched_.count(); }
  // Waits until at least n readers are matched on this writer's side (only then does a reliable
  // write reach them all), or until the timeout. Returns whether they are.
  bool wait_for_readers(int n, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(match_mutex_);
    return match_cv_.wait_for(lock, timeout, [&] { return matched_.count() >= n; });
  }
  // Waits until every matched reliable reader has acknowledged every sample written, or the timeout.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(timeout).count();
    const eprosima::fastrtps::Duration_t d(static_cast<std::int32_t>(ns / 1000000000),
                                           static_cast<std::uint32_t>(ns % 1000000000));
    return writer_->wait_for_acknowledgments(d) == ReturnCode_t::RETCODE_OK;
  }
  std::uint32_t deadline_misses() const { return deadline_misses_.load(); }
  // The names of the participants whose readers are matched now.
  std::vector<std::string> matched_participants() const {
    std::vector<std::string> names;
    for (const auto& p : matched_.prefixes()) names.push_back(participant_.peer_name(p));
    return names;
  }

 private:
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override {
    {
      std::lock_guard<std::mutex> lock(match_mutex_);
      matched_.update(s.current_count, s.current_count_change, s.last_subscription_handle);
    }
    match_cv_.notify_all();
  }
  void on_offered_deadline_missed(eprosima::fastdds::dds::DataWriter*,
                                  const eprosima::fastdds::dds::OfferedDeadlineMissedStatus& s) override {
    deadline_misses_ = s.total_count;
  }
  Participant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::unique_ptr<LivelinessKeeper> keeper_;
  MatchedEndpoints matched_;
  std::atomic<std::uint32_t> deadline_misses_{0};
  std::mutex match_mutex_;
  std::condition_variable match_cv_;
};

// Before a process lets its writers go (its normal end): waits until every matched reliable reader
// has acknowledged what they wrote, at most timeout for all of them together. A reader behind (a
// second recorder, a monitor, the recorder on a loaded machine) then gets the end of the flight
// instead of losing it with the process. False when some were not acknowledged in time.
template <typename... W>
bool flush_writers(std::chrono::milliseconds timeout, W&... writers) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  bool all = true;
  auto one = [&](auto& writer) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
    all = writer.wait_for_acknowledgments(std::max(left, std::chrono::milliseconds(0))) && all;
  };
  (one(writers), ...);
  return all;
}

// The part of every reader that a node's callbacks attach to. A handler runs in the DDS listener
// thread under a mutex, so detach() returns only once no call is in progress and none can start:
// whoever attached a handler detaches it before anything the handler touches is destroyed (see
// ListenerStepper), and the reader detaches whatever is left before it is deleted.
class ReaderBase {
 public:
  virtual ~ReaderBase() = default;
  // Work to do in the DDS listener thread when data arrives: a node that answers there saves the
  // wake-up of its main thread, one context switch per hop. The handler returns false when it could
  // not do the work (then the Signal wakes the main thread, as without a handler).
  void attach(std::function<bool()> handler) {
    std::lock_guard<std::mutex> lock(handler_mutex_);
    handler_ = std::move(handler);
  }
  void detach() {
    std::lock_guard<std::mutex> lock(handler_mutex_);
    handler_ = nullptr;
  }

 protected:
  // True when a handler ran and did the work.
  bool run_handler() {
    std::lock_guard<std::mutex> lock(handler_mutex_);
    return handler_ && handler_();
  }

 private:
  std::mutex handler_mutex_;
  std::function<bool()> handler_;
};

template <typename Msg>
class Reader : public ReaderBase, private eprosima::fastdds::dds::DataReaderListener {
 public:
  Reader(Participant& p, Signal& signal, const std::string& profile = TopicTraits<Msg>::kReaderProfile)
      : participant_(p), signal_(signal) {
    eprosima::fastdds::dds::DataReaderQos qos;
    if (p.subscriber()->get_datareader_qos_from_profile(profile, qos) == ReturnCode_t::RETCODE_OK) {
      p.apply_deadline(qos.deadline());
      per_writer_ = static_cast<std::size_t>(std::max(1, qos.history().depth));
      reader_ = p.subscriber()->create_datareader(p.reader_topic<Msg>(), qos, this);
    }
    if (!reader_)
      throw DdsError(std::string("cannot create the reader of ") + TopicTraits<Msg>::kName + " from QoS profile '" +
                     profile + "' (is it in the QoS file?)");
  }
  ~Reader() override {
    detach();
    reader_->set_listener(nullptr);
    // A listener call that began before set_listener(nullptr) may still be taking from the reader.
    while (in_listener_.load() > 0) std::this_thread::yield();
    participant_.subscriber()->delete_datareader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // The next unread sample, oldest first; nullopt when there is none.
  std::optional<Msg> take() {
    auto s = take_sample();
    if (!s) return std::nullopt;
    return std::move(s->msg);
  }
  // The same, with the writer it came from, when it was written and received (Fast DDS's clock: the
  // system clock, ns since the Unix epoch) and the writer's sequence number of the sample.
  struct Sample {
    Msg msg;
    eprosima::fastdds::dds::InstanceHandle_t writer;
    std::int64_t source_timestamp_ns = 0;
    std::int64_t reception_timestamp_ns = 0;
    std::uint64_t writer_sequence = 0;
  };
  std::optional<Sample> take_sample() {
    // Only the listener takes from DDS (drain_into_inbox): it may run with Fast DDS's reader lock
    // held, so taking from DDS here, under inbox_mutex_, would invert the order (a deadlock seen in
    // realtime flights).
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    if (inbox_.empty()) return std::nullopt;
    Sample s = std::move(inbox_.front());
    inbox_.pop_front();
    const auto it = queued_.find(writer_id(s.writer));
    if (it != queued_.end() && --it->second == 0) queued_.erase(it);
    return s;
  }
  // Samples a writer's newer ones pushed out of its own queue (a flood, or a reader far behind).
  std::uint64_t overflowed() const {
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    return overflowed_;
  }
  int matched() const { return matched_.count(); }
  std::uint32_t deadline_misses() const { return deadline_misses_.load(); }
  // The participants (GUID prefix) whose writers are matched now.
  std::vector<std::string> matched_writer_prefixes() const { return matched_.prefixes(); }
  // Whether the writer with this writer_id is matched and alive (its liveliness not lost).
  bool writer_live(std::uint64_t id) const { return matched_.live(id); }
  // The name of the participant of the matched writer with this writer_id.
  std::string writer_participant(std::uint64_t id) const { return participant_.peer_name(matched_.prefix_of(id)); }
  // The names of the participants whose writers are matched now; "(not alive)" after a name
  // whose writer's liveliness was lost (a process killed: its match lasts until its lease expires).
  std::vector<std::string> matched_participants() const {
    std::vector<std::string> names;
    for (const auto& p : matched_.prefixes())
      names.push_back(participant_.peer_name(p) + (matched_.alive(p) ? "" : " (not alive)"));
    return names;
  }
  // The requested deadline of this reader's profile [s]; infinite when it has none.
  double deadline_s() const {
    const auto& d = reader_->get_qos().deadline().period;
    if (d == eprosima::fastrtps::c_TimeInfinite) return 1e300;
    return static_cast<double>(d.seconds) + 1e-9 * static_cast<double>(d.nanosec);
  }

 private:
  // The DataReader as Fast DDS passes it, not reader_: a matched writer's history can arrive
  // before create_datareader has returned (reader_ still null: the recorder crashed at tick 0 under
  // ASan, five recorders on the domain).
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    ++in_listener_;
    {
      std::lock_guard<std::mutex> lock(inbox_mutex_);
      drain_into_inbox(reader);
    }
    if (!run_handler()) signal_.notify();
    --in_listener_;
  }
  // Every sample goes from DDS into the inbox as it arrives (in the listener thread), kept per
  // writer up to the profile's history depth: a writer that floods the reader pushes out only its
  // own oldest samples, never another writer's, as the one KEEP_LAST history per instance (the
  // vehicle) did. Called with inbox_mutex_ held.
  void drain_into_inbox(eprosima::fastdds::dds::DataReader* reader) {
    Sample s;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&s.msg, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      s.writer = info.publication_handle;
      s.source_timestamp_ns = info.source_timestamp.to_ns();
      s.reception_timestamp_ns = info.reception_timestamp.to_ns();
      s.writer_sequence = info.sample_identity.sequence_number().to64long();
      const std::uint64_t id = writer_id(s.writer);
      std::size_t& queued = queued_[id];
      if (queued < per_writer_) {
        ++queued;
      } else {
        for (auto it = inbox_.begin(); it != inbox_.end(); ++it)
          if (writer_id(it->writer) == id) {
            inbox_.erase(it);
            break;
          }
        ++overflowed_;
      }
      inbox_.push_back(s);
    }
  }
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
    matched_.update(s.current_count, s.current_count_change, s.last_publication_handle);
    signal_.notify();
  }
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& s) override {
    if (s.alive_count_change < 0) matched_.set_alive(s.last_publication_handle, false);
    if (s.alive_count_change > 0) matched_.set_alive(s.last_publication_handle, true);
    signal_.notify();
  }
  void on_requested_deadline_missed(eprosima::fastdds::dds::DataReader*,
                                    const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& s) override {
    deadline_misses_ = s.total_count;
    signal_.notify();
  }
  Participant& participant_;
  Signal& signal_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::atomic<int> in_listener_{0};  // on_data_available calls in progress
  mutable std::mutex inbox_mutex_;
  std::deque<Sample> inbox_;                     // arrival order
  std::map<std::uint64_t, std::size_t> queued_;  // writer_id -> its samples in the inbox
  std::size_t per_writer_ = 8;
  std::uint64_t overflowed_ = 0;
  MatchedEndpoints matched_;
  std::atomic<std::uint32_t> deadline_misses_{0};
};

}  // namespace auv::dds

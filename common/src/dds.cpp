#include "auv/common/dds.hpp"

#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>

#include <openssl/evp.h>
#include <openssl/x509.h>

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastrtps/log/Log.h>
#include <fastdds/dds/topic/IContentFilter.hpp>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>

#include "auv/common/config_dir.hpp"
#include "auv/common/runtime.hpp"

namespace auv::dds {

using eprosima::fastdds::dds::DomainParticipantFactory;
using eprosima::fastrtps::types::ReturnCode_t;

std::string default_qos_file() {
  try {
    return config_dir() + "/qos/auv_qos.xml";
  } catch (const ConfigDirError& e) {
    throw DdsError(std::string("no default QoS profiles (give --qos FILE): ") + e.what());
  }
}

namespace {

// Loads the profiles once per process. Fast DDS reads $FASTRTPS_DEFAULT_PROFILES_FILE by itself;
// an explicit file (or the repository default) is loaded on top. A DEFAULT_FASTRTPS_PROFILES.xml that
// happens to lie in the working directory is never picked up silently.
void load_profiles_once(const std::string& qos_file) {
  static std::mutex m;
  static std::string loaded;
  std::lock_guard<std::mutex> lock(m);
  if (!loaded.empty()) {
    if (loaded != qos_file) throw DdsError("QoS profiles already loaded from " + loaded);
    return;
  }
  setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
  auto* factory = DomainParticipantFactory::get_instance();
  const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  if (env && qos_file == env) {
    if (factory->load_profiles() != ReturnCode_t::RETCODE_OK)
      throw DdsError("cannot load the QoS profiles of FASTRTPS_DEFAULT_PROFILES_FILE=" + qos_file);
  } else if (factory->load_XML_profiles_file(qos_file) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("cannot load the QoS profiles file " + qos_file);
  }
  loaded = qos_file;
}

// PKI-DH authentication, signed governance and permissions, AES-GCM: the builtin plugins. The
// file URIs must be absolute, which is why they are set here rather than in the committed XML.
void add_security(eprosima::fastdds::dds::DomainParticipantQos& pqos, const std::string& dir, const std::string& name) {
  char* real = realpath(dir.c_str(), nullptr);
  if (!real) throw DdsError("security folder " + dir + " not found (make it with scripts/make_security.sh)");
  const std::string base = real;
  std::free(real);
  const std::string files[] = {base + "/ca_cert.pem", base + "/" + name + "_cert.pem", base + "/" + name + "_key.pem",
                               base + "/governance.p7s", base + "/permissions.p7s"};
  for (const auto& f : files)
    if (access(f.c_str(), R_OK) != 0) throw DdsError("security: cannot read " + f);
  auto& props = pqos.properties().properties();
  auto add = [&](const std::string& key, const std::string& value) { props.emplace_back(key, value); };
  const std::string uri = "file://";
  add("dds.sec.auth.plugin", "builtin.PKI-DH");
  add("dds.sec.auth.builtin.PKI-DH.identity_ca", uri + files[0]);
  add("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri + files[1]);
  add("dds.sec.auth.builtin.PKI-DH.private_key", uri + files[2]);
  add("dds.sec.access.plugin", "builtin.Access-Permissions");
  add("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri + files[0]);
  add("dds.sec.access.builtin.Access-Permissions.governance", uri + files[3]);
  add("dds.sec.access.builtin.Access-Permissions.permissions", uri + files[4]);
  add("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace

std::string participant_of(const eprosima::fastdds::dds::InstanceHandle_t& endpoint) {
  const eprosima::fastrtps::rtps::GUID_t guid = eprosima::fastrtps::rtps::iHandle2GUID(endpoint);
  char hex[2 * eprosima::fastrtps::rtps::GuidPrefix_t::size + 1];
  for (std::size_t i = 0; i < eprosima::fastrtps::rtps::GuidPrefix_t::size; ++i)
    std::snprintf(hex + 2 * i, 3, "%02x", guid.guidPrefix.value[i]);
  return hex;
}

std::uint64_t writer_id(const eprosima::fastdds::dds::InstanceHandle_t& h) {
  std::uint64_t v = 1469598103934665603ULL;  // FNV-1a over the 16 bytes of the GUID
  for (int i = 0; i < 16; ++i) v = (v ^ h.value[i]) * 1099511628211ULL;
  return v == 0 ? 1 : v;  // 0 means "none"
}

namespace {
std::string prefix_text(const eprosima::fastrtps::rtps::GuidPrefix_t& p) {
  char hex[2 * eprosima::fastrtps::rtps::GuidPrefix_t::size + 1];
  for (std::size_t i = 0; i < eprosima::fastrtps::rtps::GuidPrefix_t::size; ++i)
    std::snprintf(hex + 2 * i, 3, "%02x", p.value[i]);
  return hex;
}
}  // namespace

// Under DDS-Security (builtin PKI-DH) a participant's GUID prefix is a 1 bit and then the first 47
// bits of the SHA-256 of its certificate's subject (DER), and the handshake refuses a peer whose
// signed participant data carries a GUID prefix that is not from its certificate's subject (Fast
// DDS 2.9.1 does not compare that GUID with the one the peer speaks with; a Fast DDS participant's
// are one). The subject its identity token names (dds.cert.sn, OpenSSL's one-line form
// "/O=.../CN=...", not checked by Fast DDS itself) is proven when, rebuilt and hashed, it gives
// those 47 bits. A subject that does not rebuild so (a '/' in a value, another string type) is not.
bool subject_gives_prefix(const std::string& subject, const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  if (subject.size() < 2 || subject[0] != '/') return false;
  X509_NAME* name = X509_NAME_new();
  if (!name) return false;
  bool ok = true;
  for (std::size_t at = 0; ok && at < subject.size();) {
    const std::size_t next = subject.find('/', at + 1);
    const std::string field = subject.substr(at + 1, next == std::string::npos ? std::string::npos : next - at - 1);
    const std::size_t eq = field.find('=');
    ok = eq != std::string::npos && eq > 0 &&
         X509_NAME_add_entry_by_txt(name, field.substr(0, eq).c_str(), MBSTRING_UTF8,
                                    reinterpret_cast<const unsigned char*>(field.c_str() + eq + 1), -1, -1, 0) == 1;
    at = next == std::string::npos ? subject.size() : next;
  }
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  ok = ok && X509_NAME_digest(name, EVP_sha256(), md, &length) == 1 && length >= 6;
  X509_NAME_free(name);
  if (!ok || (prefix.value[0] & 0x80) == 0) return false;
  for (int i = 0; i < 6; ++i) {
    const unsigned char bits =
        static_cast<unsigned char>(prefix.value[i] << 1 | (i < 5 ? prefix.value[i + 1] >> 7 : 0));
    if ((i < 5 ? md[i] : md[5] & 0xFE) != bits) return false;
  }
  return true;
}

// The CN of a one-line subject ("" without one).
std::string common_name(const std::string& subject) {
  const std::size_t at = subject.rfind("/CN=");
  if (at == std::string::npos) return "";
  const std::size_t end = subject.find('/', at + 1);
  return subject.substr(at + 4, end == std::string::npos ? std::string::npos : end - at - 4);
}

// The vehicle a one-line subject is for ("/.../OU=vehicle_N/...", scripts/make_security.sh
// --vehicle N), "" when it names none (then the vehicle an announcement names stays a claim).
std::string vehicle_of_subject(const std::string& subject) {
  const std::size_t at = subject.find("/OU=vehicle_");
  if (at == std::string::npos) return "";
  const std::size_t from = at + 12, end = subject.find('/', from);
  return subject.substr(from, end == std::string::npos ? std::string::npos : end - from);
}

namespace {
// A field of a USER_DATA announcement ("auv program=NAME vehicle=N ...": vehicle_side.cpp's announce).
std::string announced(const std::string& user_data, const std::string& key) {
  std::istringstream in(user_data);
  std::string word;
  while (in >> word)
    if (word.rfind(key + "=", 0) == 0) return word.substr(key.size() + 1);
  return "";
}
std::string announced_program(const std::string& user_data) { return announced(user_data, "program"); }

// The identity a program speaks with: its own certificate, but the recorder's launch check (its
// preflight) is the recorder's.
std::string identity_of(const std::string& program) { return program == "auv_preflight" ? "auv_recorder" : program; }
}  // namespace

void Participant::judge(const std::string& prefix, Peer& peer) {
  const std::string before = peer.shown.refused;
  peer.shown = peer.claimed;
  if (!secure_) return;
  peer.shown.user_data.clear();
  if (!peer.authenticated) {
    peer.shown.refused = "not authenticated";
    return;
  }
  const std::string cn = subject_gives_prefix(peer.subject, peer.guid) ? common_name(peer.subject) : "";
  const std::string program = announced_program(peer.claimed.user_data);
  const std::string shown_subject = "\"" + peer.subject.substr(0, 128) + "\"";  // a hostile peer's text, bounded
  if (cn.empty()) {
    peer.shown.name.clear();
    peer.shown.refused = "its certificate subject " + shown_subject + " is not the one its GUID was proven with";
  } else {
    peer.shown.name = cn;
    const std::string vehicle = vehicle_of_subject(peer.subject),
                      claimed_vehicle = announced(peer.claimed.user_data, "vehicle");
    if (identity_of(program) != cn)
      peer.shown.refused =
          (program.empty() ? std::string("it announces no program") : "it announces program=" + program.substr(0, 64)) +
          ", but its certificate is CN=" + cn;
    else if (!vehicle.empty() && claimed_vehicle != vehicle)
      peer.shown.refused = "it announces vehicle=" + claimed_vehicle.substr(0, 16) +
                           ", but its certificate is vehicle " + vehicle.substr(0, 16) + "'s (OU=vehicle_" +
                           vehicle.substr(0, 16) + ")";
    else peer.shown.user_data = peer.claimed.user_data;
  }
  if (!peer.shown.refused.empty() && peer.shown.refused != before)  // said once, when authenticated
    std::cerr << name_ << ": warning: participant \"" << peer.claimed.name.substr(0, 64) << "\" (" << prefix
              << ") is not taken for what it announces: " << peer.shown.refused << std::endl;
}

void Participant::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                           eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
  const std::string prefix = prefix_text(info.info.m_guid.guidPrefix);
  std::lock_guard<std::mutex> lock(peers_mutex_);
  if (info.status == Status::REMOVED_PARTICIPANT || info.status == Status::DROPPED_PARTICIPANT) {
    peers_.erase(prefix);
    authentication_.erase(prefix);
    return;
  }
  const auto& data = info.info.m_userData.getValue();
  Peer& peer = peers_[prefix];
  peer.guid = info.info.m_guid.guidPrefix;
  peer.claimed.name = info.info.m_participantName.to_string();
  peer.claimed.user_data.assign(data.begin(), data.end());
#if HAVE_SECURITY
  peer.subject.clear();
  for (const auto& property : info.info.identity_token_.properties())
    if (property.name() == "dds.cert.sn") peer.subject = property.value();
#endif
  const auto outcome = authentication_.find(prefix);
  peer.authenticated = outcome != authentication_.end() && outcome->second;
  judge(prefix, peer);
}

#if HAVE_SECURITY
// Fast DDS calls this when the handshake with a peer ended, before it matches the peer's endpoints.
void Participant::onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant*,
                                              eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantAuthenticationInfo;
  const std::string prefix = prefix_text(info.guid.guidPrefix);
  std::lock_guard<std::mutex> lock(peers_mutex_);
  const bool authorized = info.status == Status::AUTHORIZED_PARTICIPANT;
  authentication_[prefix] = authorized;
  const auto it = peers_.find(prefix);
  if (it == peers_.end()) return;
  it->second.authenticated = authorized;
  judge(prefix, it->second);
}
#endif

void Participant::on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                         eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) {
  if (endpoint_observer_) endpoint_observer_->on_writer(info);
}

void Participant::on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                          eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) {
  if (endpoint_observer_) endpoint_observer_->on_reader(info);
}

std::map<std::string, PeerInfo> Participant::peers() const {
  std::lock_guard<std::mutex> lock(peers_mutex_);
  std::map<std::string, PeerInfo> out;
  for (const auto& [prefix, peer] : peers_) out.emplace(prefix, peer.shown);
  return out;
}

std::size_t Participant::awaiting_authentication() const {
  if (!secure_) return 0;
  std::lock_guard<std::mutex> lock(peers_mutex_);
  std::size_t n = 0;
  for (const auto& entry : peers_) n += authentication_.count(entry.first) == 0 ? 1 : 0;
  return n;
}

std::string Participant::peer_name(const std::string& prefix) const {
  if (prefix == prefix_) return "this process";
  std::lock_guard<std::mutex> lock(peers_mutex_);
  const auto it = peers_.find(prefix);
  return it == peers_.end() ? "a participant not yet discovered" : it->second.shown.name;
}

void Signal::notify() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = true;
  }
  cv_.notify_all();
}

Signal::Signal() : stop_wake_id_(on_stop_wake([this] { notify(); })) {}
Signal::~Signal() { forget_stop_wake(stop_wake_id_); }

bool Signal::wait_until(std::chrono::steady_clock::time_point deadline) {
  std::unique_lock<std::mutex> lock(mutex_);
  const bool woke = cv_.wait_until(lock, deadline, [this] { return pending_; });
  pending_ = false;
  return woke;
}

Participant::Participant(const DdsOptions& options, const std::string& name)
    : endpoint_observer_(options.endpoint_observer),
      deadline_s_(options.deadline_s),
      filter_(options.filter_by_vehicle),
      filter_vehicle_(options.filter_vehicle),
      secure_(!options.security_dir.empty()),
      name_(name) {
  std::string qos = options.qos_file;
  if (qos.empty()) {
    const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE");
    qos = env && *env ? env : default_qos_file();
  }
  // Fast DDS logs warnings to stdout; keep only errors so a progress line stays readable.
  eprosima::fastdds::dds::Log::SetVerbosity(eprosima::fastdds::dds::Log::Error);
  load_profiles_once(qos);
  auto* factory = DomainParticipantFactory::get_instance();
  eprosima::fastdds::dds::DomainParticipantQos pqos;
  if (factory->get_participant_qos_from_profile(options.participant_profile, pqos) != ReturnCode_t::RETCODE_OK)
    throw DdsError("participant profile '" + options.participant_profile + "' not found in " + qos);
  pqos.name(name);
  // A Discovery Server client (auv_participant_discovery_server): the servers' addresses from
  // AUV_DISCOVERY_SERVER ("IP:PORT[;IP:PORT...]", the ROS_DISCOVERY_SERVER syntax) over the XML's.
  using eprosima::fastrtps::rtps::DiscoveryProtocol_t;
  auto& discovery = pqos.wire_protocol().builtin.discovery_config;
  const char* servers = std::getenv("AUV_DISCOVERY_SERVER");
  if (servers && *servers &&
      (discovery.discoveryProtocol == DiscoveryProtocol_t::CLIENT ||
       discovery.discoveryProtocol == DiscoveryProtocol_t::SUPER_CLIENT)) {
    eprosima::fastdds::rtps::RemoteServerList_t list;
    if (!eprosima::fastdds::rtps::load_environment_server_info(servers, list))
      throw DdsError(std::string("AUV_DISCOVERY_SERVER='") + servers + "' is not IP:PORT[;IP:PORT...]");
    discovery.m_DiscoveryServers = list;
  }
  if (!options.user_data.empty())
    pqos.user_data().data_vec(
        std::vector<eprosima::fastrtps::rtps::octet>(options.user_data.begin(), options.user_data.end()));
  if (!options.security_dir.empty()) add_security(pqos, options.security_dir, name);
  // The listener hears discovery only (no data callbacks: every reader and writer has its own).
  participant_ = factory->create_participant(options.domain_id, pqos, this, eprosima::fastdds::dds::StatusMask::none());
  if (!participant_)
    throw DdsError("cannot create the DDS participant '" + name + "' in domain " + std::to_string(options.domain_id));
  prefix_ = prefix_text(participant_->guid().guidPrefix);
  eprosima::fastdds::dds::PublisherQos pub_qos = eprosima::fastdds::dds::PUBLISHER_QOS_DEFAULT;
  eprosima::fastdds::dds::SubscriberQos sub_qos = eprosima::fastdds::dds::SUBSCRIBER_QOS_DEFAULT;
  if (!options.partition.empty() && !options.filter_by_vehicle) {
    pub_qos.partition().push_back(options.partition.c_str());
    sub_qos.partition().push_back(options.partition.c_str());
  }
  publisher_ = participant_->create_publisher(pub_qos);
  subscriber_ = participant_->create_subscriber(sub_qos);
  if (!publisher_ || !subscriber_) throw DdsError("cannot create the publisher/subscriber");
}

Participant::~Participant() {
  if (!participant_) return;
  participant_->set_listener(nullptr);  // discovery must not call into a participant being destroyed
  participant_->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

namespace {
// The content filter "vehicle_id = N" without type objects (fastddsgen ran without -typeobject, so
// Fast DDS's SQL filter cannot see the fields): every topic type starts with @key vehicle_id, the
// first four bytes after the CDR encapsulation header, in the byte order that header names.
constexpr const char* kVehicleFilter = "AUV_VEHICLE_ID";

class VehicleFilter final : public eprosima::fastdds::dds::IContentFilter {
 public:
  explicit VehicleFilter(std::uint32_t id) : id_(id) {}
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&, const GUID_t&) const override {
    if (payload.length < 8) return false;
    const auto* d = payload.data;
    const bool little = (d[1] & 1) != 0;  // CDR_LE = 0x0001, CDR_BE = 0x0000
    const std::uint32_t v = little ? (d[4] | d[5] << 8 | d[6] << 16 | static_cast<std::uint32_t>(d[7]) << 24)
                                   : (static_cast<std::uint32_t>(d[4]) << 24 | d[5] << 16 | d[6] << 8 | d[7]);
    return v == id_;
  }

 private:
  std::uint32_t id_;
};

class VehicleFilterFactory : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(const char*, const char*, const eprosima::fastdds::dds::TopicDataType*,
                                     const char*, const ParameterSeq& parameters,
                                     eprosima::fastdds::dds::IContentFilter*& filter) override {
    if (parameters.length() != 1) return ReturnCode_t::RETCODE_BAD_PARAMETER;
    delete static_cast<VehicleFilter*>(filter);  // IContentFilter has no virtual destructor
    filter = new VehicleFilter(static_cast<std::uint32_t>(std::stoul(parameters[0])));
    return ReturnCode_t::RETCODE_OK;
  }
  ReturnCode_t delete_content_filter(const char*, eprosima::fastdds::dds::IContentFilter* filter) override {
    delete static_cast<VehicleFilter*>(filter);
    return ReturnCode_t::RETCODE_OK;
  }
};

VehicleFilterFactory& vehicle_filter_factory() {
  static VehicleFilterFactory factory;  // lives as long as the process: Fast DDS keeps a pointer to it
  return factory;
}
}  // namespace

eprosima::fastdds::dds::TopicDescription* Participant::filtered(eprosima::fastdds::dds::Topic* topic) {
  const std::string name = topic->get_name() + "/vehicle_" + std::to_string(filter_vehicle_);
  auto it = filtered_.find(name);
  if (it != filtered_.end()) return it->second;
  if (!participant_->lookup_content_filter_factory(kVehicleFilter))
    participant_->register_content_filter_factory(kVehicleFilter, &vehicle_filter_factory());
  auto* cft = participant_->create_contentfilteredtopic(name, topic, "vehicle_id = %0",
                                                        {std::to_string(filter_vehicle_)}, kVehicleFilter);
  if (!cft) throw DdsError("cannot create the content-filtered topic " + name);
  filtered_[name] = cft;
  return cft;
}

eprosima::fastdds::dds::Topic* Participant::topic_for(const std::string& name,
                                                      eprosima::fastdds::dds::TypeSupport type) {
  auto it = topics_.find(name);
  if (it != topics_.end()) return it->second;
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK)
    throw DdsError("cannot register the type of topic " + name);
  auto* t = participant_->create_topic(name, type.get_type_name(), eprosima::fastdds::dds::TOPIC_QOS_DEFAULT);
  if (!t) throw DdsError("cannot create topic " + name);
  topics_[name] = t;
  return t;
}

LivelinessKeeper::LivelinessKeeper(eprosima::fastdds::dds::DataWriter* writer, std::chrono::nanoseconds lease)
    : writer_(writer),
      idle_(std::chrono::duration_cast<std::chrono::nanoseconds>(lease * kIdleShare)),
      last_(std::chrono::steady_clock::now()),
      thread_([this] { run(); }) {}

LivelinessKeeper::~LivelinessKeeper() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void LivelinessKeeper::wrote() {
  std::lock_guard<std::mutex> lock(mutex_);
  last_ = std::chrono::steady_clock::now();
}

// Sleeps until the writer has been idle for idle_ since its last sample or assertion, then asserts;
// a sample written meanwhile moves the wake-up on.
void LivelinessKeeper::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    const auto due = last_ + idle_;
    if (std::chrono::steady_clock::now() < due) {
      cv_.wait_until(lock, due);
      continue;
    }
    last_ = std::chrono::steady_clock::now();
    lock.unlock();
    writer_->assert_liveliness();
    ++assertions_;
    lock.lock();
  }
}

}  // namespace auv::dds

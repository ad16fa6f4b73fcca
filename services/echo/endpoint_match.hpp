// auv_echo --list: the writers and readers discovery announced, and whether each pair matches.
// Fast DDS 2.9 does not implement get_matched_subscriptions / get_matched_publications, so the match
// is decided here from what discovery carries, by the DDS rules: same topic and type, a partition
// in common, and requested/offered QoS compatible (reliability, durability, deadline, liveliness,
// ownership). No DDS here: unit-tested on plain values.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace auv::echo {

constexpr double kInfinite = std::numeric_limits<double>::infinity();

// Kinds in the order of the DDS compatibility rule ("offered >= requested").
enum class Durability { kVolatile = 0, kTransientLocal = 1, kTransient = 2, kPersistent = 3 };
enum class Liveliness { kAutomatic = 0, kManualByParticipant = 1, kManualByTopic = 2 };

struct EndpointQos {
  bool reliable = false;
  Durability durability = Durability::kVolatile;
  double deadline_s = kInfinite;
  Liveliness liveliness = Liveliness::kAutomatic;
  double liveliness_lease_s = kInfinite;
  bool exclusive_ownership = false;
  std::vector<std::string> partitions;  // empty: the default partition ""
};

struct Endpoint {
  bool writer = false;
  std::string guid;         // "prefix|entity", hex
  std::string participant;  // GUID prefix of its participant, hex
  std::string topic;
  std::string type;
  EndpointQos qos;
};

// A partition list and another have a name in common; names may be fnmatch patterns (vehicle_*),
// two patterns match only when they are the same text. The empty list is the default partition.
bool partitions_match(const std::vector<std::string>& a, const std::vector<std::string>& b);

// Why this writer and this reader do not match ("" when they do): the first rule they break.
std::string mismatch(const Endpoint& writer, const Endpoint& reader);

// "reliable transient_local deadline 0.75 s liveliness automatic 1 s partitions vehicle_1"
std::string qos_text(const EndpointQos& q);

// A participant as the listing names it.
struct ParticipantInfo {
  std::string name;
  std::string user_data;
};

// The listing: per topic (sorted), its type(s), each writer and reader with its participant's name
// and QoS, the endpoints of the other side it matches and those it does not (with the reason).
// vehicle_partition: when not empty, only endpoints whose partitions match it.
std::string list_text(const std::vector<Endpoint>& endpoints,
                      const std::map<std::string, ParticipantInfo>& participants, const std::string& partition_filter);
std::string list_json(const std::vector<Endpoint>& endpoints,
                      const std::map<std::string, ParticipantInfo>& participants, const std::string& partition_filter);

}  // namespace auv::echo

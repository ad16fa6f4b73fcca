#include "endpoint_match.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "sample_format.hpp"

namespace auv::echo {

namespace {

bool is_pattern(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

bool names_match(const std::string& a, const std::string& b) {
  if (a == b) return true;
  const bool pa = is_pattern(a), pb = is_pattern(b);
  if (pa && pb) return false;
  if (pa) return fnmatch(a.c_str(), b.c_str(), 0) == 0;
  if (pb) return fnmatch(b.c_str(), a.c_str(), 0) == 0;
  return false;
}

std::string seconds(double s) {
  if (std::isinf(s)) return "infinite";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

const char* durability_name(Durability d) {
  switch (d) {
    case Durability::kVolatile:
      return "volatile";
    case Durability::kTransientLocal:
      return "transient_local";
    case Durability::kTransient:
      return "transient";
    case Durability::kPersistent:
      return "persistent";
  }
  return "?";
}

const char* liveliness_name(Liveliness l) {
  switch (l) {
    case Liveliness::kAutomatic:
      return "automatic";
    case Liveliness::kManualByParticipant:
      return "manual_by_participant";
    case Liveliness::kManualByTopic:
      return "manual_by_topic";
  }
  return "?";
}

std::string partitions_text(const std::vector<std::string>& p) {
  if (p.empty()) return "(default)";
  std::string t;
  for (const auto& n : p) t += (t.empty() ? "" : ",") + n;
  return t;
}

bool in_filter(const Endpoint& e, const std::string& filter) {
  return filter.empty() || partitions_match(e.qos.partitions, {filter});
}

std::string name_of(const std::map<std::string, ParticipantInfo>& participants, const std::string& prefix) {
  const auto it = participants.find(prefix);
  return it == participants.end() || it->second.name.empty() ? "(unknown participant)" : it->second.name;
}

// Endpoints of one topic, writers first, each group by participant name.
std::map<std::string, std::vector<const Endpoint*>> by_topic(const std::vector<Endpoint>& endpoints,
                                                             const std::map<std::string, ParticipantInfo>& participants,
                                                             const std::string& filter) {
  std::map<std::string, std::vector<const Endpoint*>> topics;
  for (const Endpoint& e : endpoints)
    if (in_filter(e, filter)) topics[e.topic].push_back(&e);
  for (auto& [t, list] : topics)
    std::stable_sort(list.begin(), list.end(), [&](const Endpoint* a, const Endpoint* b) {
      if (a->writer != b->writer) return a->writer;
      return name_of(participants, a->participant) < name_of(participants, b->participant);
    });
  return topics;
}

}  // namespace

bool partitions_match(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  const std::vector<std::string> da = a.empty() ? std::vector<std::string>{""} : a;
  const std::vector<std::string> db = b.empty() ? std::vector<std::string>{""} : b;
  for (const auto& x : da)
    for (const auto& y : db)
      if (names_match(x, y)) return true;
  return false;
}

std::string mismatch(const Endpoint& w, const Endpoint& r) {
  if (w.topic != r.topic) return "topic " + w.topic + " vs " + r.topic;
  if (w.type != r.type) return "type " + w.type + " vs " + r.type;
  if (!partitions_match(w.qos.partitions, r.qos.partitions))
    return "partitions " + partitions_text(w.qos.partitions) + " vs " + partitions_text(r.qos.partitions);
  if (!w.qos.reliable && r.qos.reliable) return "reliability: best effort writer, reliable reader";
  if (static_cast<int>(w.qos.durability) < static_cast<int>(r.qos.durability))
    return std::string("durability: writer ") + durability_name(w.qos.durability) + " < reader " +
           durability_name(r.qos.durability);
  if (w.qos.deadline_s > r.qos.deadline_s)
    return "deadline: writer offers " + seconds(w.qos.deadline_s) + ", reader requests " + seconds(r.qos.deadline_s);
  if (static_cast<int>(w.qos.liveliness) < static_cast<int>(r.qos.liveliness))
    return std::string("liveliness kind: writer ") + liveliness_name(w.qos.liveliness) + " < reader " +
           liveliness_name(r.qos.liveliness);
  if (w.qos.liveliness_lease_s > r.qos.liveliness_lease_s)
    return "liveliness lease: writer " + seconds(w.qos.liveliness_lease_s) + " > reader " +
           seconds(r.qos.liveliness_lease_s);
  if (w.qos.exclusive_ownership != r.qos.exclusive_ownership) return "ownership: shared vs exclusive";
  return "";
}

std::string qos_text(const EndpointQos& q) {
  std::string t = q.reliable ? "reliable" : "best_effort";
  t += std::string(" ") + durability_name(q.durability);
  t += " deadline " + seconds(q.deadline_s);
  t += std::string(" liveliness ") + liveliness_name(q.liveliness) + " " + seconds(q.liveliness_lease_s);
  if (q.exclusive_ownership) t += " exclusive";
  t += " partitions " + partitions_text(q.partitions);
  return t;
}

std::string list_text(const std::vector<Endpoint>& endpoints,
                      const std::map<std::string, ParticipantInfo>& participants, const std::string& filter) {
  std::string out;
  std::size_t writers = 0, readers = 0;
  for (const Endpoint& e : endpoints)
    if (in_filter(e, filter)) ++(e.writer ? writers : readers);
  out += "participants (" + std::to_string(participants.size()) + "):\n";
  for (const auto& [prefix, p] : participants)
    out += "  " + (p.name.empty() ? std::string("(unnamed)") : p.name) + "  " + prefix +
           (p.user_data.empty() ? "" : "  \"" + p.user_data + "\"") + "\n";
  const auto topics = by_topic(endpoints, participants, filter);
  out += "topics (" + std::to_string(topics.size()) + "), " + std::to_string(writers) + " writers, " +
         std::to_string(readers) + " readers" + (filter.empty() ? "" : " in partition " + filter) + ":\n";
  for (const auto& [topic, list] : topics) {
    std::set<std::string> types;
    for (const Endpoint* e : list) types.insert(e->type);
    std::string type_text;
    for (const auto& t : types) type_text += (type_text.empty() ? "" : ", ") + t;
    out += topic + "  [" + type_text + "]\n";
    for (const Endpoint* e : list) {
      out += std::string("  ") + (e->writer ? "writer " : "reader ") + name_of(participants, e->participant) + "  " +
             qos_text(e->qos) + "\n";
      std::string ok, not_ok;
      for (const Endpoint* o : list) {
        if (o->writer == e->writer) continue;
        const std::string why = e->writer ? mismatch(*e, *o) : mismatch(*o, *e);
        if (why.empty()) ok += (ok.empty() ? "" : ", ") + name_of(participants, o->participant);
        else not_ok += (not_ok.empty() ? "" : "; ") + name_of(participants, o->participant) + " (" + why + ")";
      }
      out += "      matches: " + (ok.empty() ? std::string("none") : ok) + "\n";
      if (!not_ok.empty()) out += "      does not match: " + not_ok + "\n";
    }
  }
  return out;
}

std::string list_json(const std::vector<Endpoint>& endpoints,
                      const std::map<std::string, ParticipantInfo>& participants, const std::string& filter) {
  Json who = Json::array();
  for (const auto& [prefix, p] : participants)
    who.push_back({{"guid_prefix", prefix}, {"name", p.name}, {"user_data", p.user_data}});
  Json topics = Json::array();
  for (const auto& [topic, list] : by_topic(endpoints, participants, filter)) {
    Json eps = Json::array();
    for (const Endpoint* e : list) {
      const EndpointQos& q = e->qos;
      Json matches = Json::array(), mismatches = Json::array();
      for (const Endpoint* o : list) {
        if (o->writer == e->writer) continue;
        const std::string why = e->writer ? mismatch(*e, *o) : mismatch(*o, *e);
        const std::string name = name_of(participants, o->participant);
        if (why.empty()) matches.push_back(name);
        else mismatches.push_back({{"participant", name}, {"reason", why}});
      }
      Json ep;
      ep["kind"] = e->writer ? "writer" : "reader";
      ep["participant"] = name_of(participants, e->participant);
      ep["guid"] = e->guid;
      ep["type"] = e->type;
      ep["reliable"] = q.reliable;
      ep["durability"] = durability_name(q.durability);
      ep["deadline_s"] = q.deadline_s;  // infinite: null
      ep["liveliness"] = liveliness_name(q.liveliness);
      ep["liveliness_lease_s"] = q.liveliness_lease_s;
      ep["partitions"] = q.partitions;
      ep["matches"] = std::move(matches);
      ep["mismatches"] = std::move(mismatches);
      eps.push_back(std::move(ep));
    }
    topics.push_back({{"topic", topic}, {"endpoints", std::move(eps)}});
  }
  Json out;
  out["participants"] = std::move(who);
  out["topics"] = std::move(topics);
  return dump_json(out);
}

}  // namespace auv::echo

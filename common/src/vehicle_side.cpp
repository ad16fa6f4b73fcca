#include "auv/common/vehicle_side.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include <algorithm>
#include <ctime>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "auv/common/node.hpp"
#include "auv/common/runtime.hpp"

namespace auv {

std::int64_t process_started_ns() {
  static const std::int64_t started = [] {
    timespec ts{};
    clock_gettime(CLOCK_REALTIME, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
  }();
  return started;
}

namespace {
std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}
}  // namespace

std::string announce(const std::string& program, std::uint32_t vehicle_id) {
  const bool vehicle_side = program == "auv_plant" || program == "auv_bridge" || program == "auv_replay";
  std::ostringstream o;
  o << "auv program=" << program << " vehicle=" << vehicle_id << " host=" << host_name() << " pid=" << getpid()
    << " started_ns=" << process_started_ns() << " side=" << (vehicle_side ? "vehicle" : "control");
  return o.str();
}

std::optional<Announcement> parse_announcement(const std::string& user_data) {
  std::istringstream in(user_data);
  std::string word;
  if (!(in >> word) || word != "auv") return std::nullopt;
  Announcement a;
  bool have_vehicle = false, have_start = false;
  while (in >> word) {
    const auto eq = word.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = word.substr(0, eq), value = word.substr(eq + 1);
    try {
      if (key == "program") a.program = value;
      else if (key == "host") a.host = value;
      else if (key == "vehicle") {
        a.vehicle_id = static_cast<std::uint32_t>(std::stoul(value));
        have_vehicle = true;
      } else if (key == "pid") a.pid = std::stol(value);
      else if (key == "started_ns") {
        a.started_ns = std::stoll(value);
        have_start = true;
      } else if (key == "side") a.vehicle_side = value == "vehicle";
    } catch (const std::exception&) {
      return std::nullopt;  // not ours to trust
    }
  }
  if (!have_vehicle || !have_start) return std::nullopt;
  return a;
}

VehicleSideGuard::VehicleSideGuard(dds::Participant& participant, std::uint32_t vehicle_id)
    : participant_(participant), vehicle_id_(vehicle_id) {}

std::string earlier_peer(const dds::Participant& participant, std::uint32_t vehicle_id,
                         const std::vector<std::string>& programs) {
  const std::int64_t started_ns = process_started_ns();
  for (const auto& [prefix, peer] : participant.peers()) {
    const auto a = parse_announcement(peer.user_data);
    if (!a || a->vehicle_id != vehicle_id) continue;
    if (std::find(programs.begin(), programs.end(), a->program) == programs.end()) continue;
    if (a->host == host_name() && a->pid > 0 && kill(static_cast<pid_t>(a->pid), 0) != 0 && errno == ESRCH) continue;
    const bool earlier = a->started_ns < started_ns || (a->started_ns == started_ns && prefix < participant.prefix());
    if (!earlier) continue;
    std::ostringstream o;
    o << a->program << " (pid " << a->pid << " on " << a->host << ", started "
      << static_cast<double>(started_ns - a->started_ns) * 1e-9 << " s before this one)";
    return o.str();
  }
  return "";
}

bool refuse_second_instance(const dds::Participant& participant, const std::string& program, std::uint32_t vehicle_id) {
  const std::string other = earlier_peer(participant, vehicle_id, {program});
  if (other.empty()) return false;
  std::cerr << program << ": refusing to start: vehicle " << vehicle_id << " is already served by " << other
            << "; one vehicle has one " << program << std::endl;
  return true;
}

namespace {
// A claim of a process on this host whose pid is gone: a killed process discovery still lists.
bool gone(const Announcement& a) {
  return a.host == host_name() && a.pid > 0 && kill(static_cast<pid_t>(a.pid), 0) != 0 && errno == ESRCH;
}

std::string describe_claim(const std::string& prefix, const dds::PeerInfo& peer, const Announcement& a) {
  std::ostringstream o;
  o << "participant \"" << peer.name.substr(0, 64) << "\" (" << prefix << ", pid " << a.pid << " on "
    << a.host.substr(0, 64) << ")";
  return o.str();
}
}  // namespace

bool AnnouncedWriters::admits(const eprosima::fastdds::dds::InstanceHandle_t& writer) {
  const std::string prefix = dds::participant_of(writer);
  if (prefix == participant_.prefix()) return true;  // this process's own samples
  if (admitted_.count(prefix)) return true;
  why_not_.clear();
  const auto peers = participant_.peers();
  const auto it = peers.find(prefix);
  const auto a = it == peers.end() ? std::nullopt : parse_announcement(it->second.user_data);
  if (a && a->vehicle_id == vehicle_id_ &&
      std::find(programs_.begin(), programs_.end(), a->program) != programs_.end()) {
    why_not_ = claim_refused(*a, peers);
    if (why_not_.empty()) {
      admitted_.emplace(prefix, a->program);
      return true;
    }
  }
  ++rejected_;
  return false;
}

std::string AnnouncedWriters::claim_refused(const Announcement& a, const std::map<std::string, dds::PeerInfo>& peers) {
  if (gone(a)) return "its pid " + std::to_string(a.pid) + " on this host is no process: a claim that cannot be true";
  if (const auto wanted = expected_.find(a.program);
      wanted != expected_.end() && (a.host != host_name() || a.pid != wanted->second))
    return "not the " + a.program + " the launcher started (pid " + std::to_string(wanted->second) + ")";
  // Several recorders of one vehicle are no conflict (each records; none speaks for another's
  // mission: recorder_logic's report_refused).
  if (a.program == "auv_recorder") return "";
  for (auto held = admitted_.begin(); held != admitted_.end(); ++held) {
    if (held->second != a.program) continue;
    const auto holder = peers.find(held->first);
    const auto h = holder == peers.end() ? std::nullopt : parse_announcement(holder->second.user_data);
    if (!h || gone(*h)) {  // left, or killed: the new one takes over (a restart)
      admitted_.erase(held);
      return "";
    }
    return a.program + " is already " + describe_claim(held->first, holder->second, *h) +
           ": a second live claim is a copy";
  }
  return "";
}

std::string AnnouncedWriters::program_of(const eprosima::fastdds::dds::InstanceHandle_t& writer) const {
  if (from_self(writer)) return self_program_;
  const auto it = admitted_.find(dds::participant_of(writer));
  return it == admitted_.end() ? "" : it->second;
}

bool AnnouncedWriters::from_self(const eprosima::fastdds::dds::InstanceHandle_t& writer) const {
  return dds::participant_of(writer) == participant_.prefix();
}

bool AnnouncedWriters::admits(const eprosima::fastdds::dds::InstanceHandle_t& writer, Health& health, std::uint64_t seq,
                              const std::string& what) {
  if (admits(writer)) return true;
  if (!why_not_.empty()) {
    health.warn(seq, "claim_conflict",
                "dropped " + what + " of tick " + std::to_string(seq) + " from " + who(writer) + ": " + why_not_);
    return false;
  }
  health.warn(seq, "unannounced_writer",
              "dropped " + what + " of tick " + std::to_string(seq) + " from " + describe(writer));
  return false;
}

namespace {
std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}
}  // namespace

std::string AnnouncedWriters::who(const eprosima::fastdds::dds::InstanceHandle_t& writer) const {
  const std::string prefix = dds::participant_of(writer);
  const auto peers = participant_.peers();
  const auto it = peers.find(prefix);
  if (it == peers.end()) return "participant " + prefix + ", not yet discovered";
  const std::string user_data = it->second.user_data.substr(0, 160);  // a hostile peer's text, bounded
  const std::string name =
      it->second.name.empty() ? "an unnamed participant" : "participant \"" + it->second.name + "\"";
  return name + " (" + prefix + "), " +
         (!it->second.refused.empty() ? "not believed: " + it->second.refused
          : user_data.empty()         ? std::string("announcing nothing")
                                      : "announcing \"" + user_data + "\"");
}

std::string AnnouncedWriters::describe(const eprosima::fastdds::dds::InstanceHandle_t& writer) const {
  const std::string w = who(writer);
  if (w.find(", not yet discovered") != std::string::npos) return w;
  return w + ": not this vehicle's " + join(programs_, " or ");
}

std::string VehicleSideGuard::earlier_vehicle_side() const {
  return earlier_peer(participant_, vehicle_id_, AnnouncedWriters::vehicle_sides());
}

bool VehicleSideGuard::refuse(const std::string& program, const ExpectedPeers& expected) const {
  const std::string other = earlier_vehicle_side();
  if (!other.empty()) {
    std::cerr << program << ": refusing to start: vehicle " << vehicle_id_ << " is already flown by " << other
              << "; one vehicle has one source of state" << std::endl;
    return true;
  }
  const std::string conflict = claim_conflict(participant_, vehicle_id_, {"auv_guidance", "auv_mpc"}, expected);
  if (conflict.empty()) return false;
  std::cerr << program << ": refusing to start, nothing was flown: " << conflict << std::endl;
  return true;
}

ExpectedPeers parse_expected_peers(const std::string& text) {
  ExpectedPeers expected;
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    const auto eq = word.find('=');
    const std::string program = eq == std::string::npos ? word : word.substr(0, eq);
    const std::string pid = eq == std::string::npos ? "" : word.substr(eq + 1);
    const bool digits = !pid.empty() && pid.size() <= 9 && pid.find_first_not_of("0123456789") == std::string::npos;
    if (program.empty() || !digits || std::stol(pid) <= 0)
      throw std::invalid_argument("'" + word.substr(0, 64) + "' is not PROGRAM=PID");
    if (!expected.emplace(program, std::stol(pid)).second) throw std::invalid_argument(program + " is named twice");
  }
  return expected;
}

std::string claim_conflict(const dds::Participant& participant, std::uint32_t vehicle_id,
                           const std::vector<std::string>& programs, const ExpectedPeers& expected) {
  const auto peers = participant.peers();
  for (const std::string& program : programs) {
    std::vector<std::string> claimants;
    const auto wanted = expected.find(program);
    for (const auto& [prefix, peer] : peers) {
      const auto a = parse_announcement(peer.user_data);
      if (!a || a->vehicle_id != vehicle_id || a->program != program || gone(*a)) continue;
      const std::string who = describe_claim(prefix, peer, *a);
      if (wanted != expected.end() && (a->host != host_name() || a->pid != wanted->second))
        return program + " of vehicle " + std::to_string(vehicle_id) + " is claimed by " + who + ", which is not the " +
               program + " the launcher started (pid " + std::to_string(wanted->second) + " on " + host_name() + ")";
      claimants.push_back(who);
    }
    if (claimants.size() > 1)
      return program + " of vehicle " + std::to_string(vehicle_id) + " is claimed by " +
             std::to_string(claimants.size()) + " live participants (" + join(claimants, ", ") +
             "); one vehicle has one " + program + ", so all but one are copies";
  }
  return "";
}

std::vector<std::string> VehicleSideLinks::state_readers() const {
  if (with_recorder_) return {"auv_guidance", "auv_mpc", "auv_recorder"};
  return {"auv_guidance", "auv_mpc"};
}

std::vector<std::string> VehicleSideLinks::target_readers() const {
  if (with_recorder_) return {"auv_guidance", "auv_recorder"};
  return {"auv_guidance"};
}

namespace {
bool has_all(const std::vector<std::string>& have, const std::vector<std::string>& wanted) {
  for (const std::string& w : wanted)
    if (std::find(have.begin(), have.end(), w) == have.end()) return false;
  return true;
}
}  // namespace

std::string VehicleSideLinks::text() const {
  return "auv/state readers: " + matched_text(state_.matched_participants(), state_readers()) +
         "; auv/target readers: " + matched_text(target_.matched_participants(), target_readers()) +
         "; auv/rudder writers: " + matched_text(rudder_.matched_participants(), {"auv_mpc"});
}

std::string VehicleSideLinks::start_gate(dds::Writer<msg::VehicleState>& state, dds::Writer<msg::TargetContact>& target,
                                         std::chrono::milliseconds timeout, std::string* warning) const {
  const auto until = std::chrono::steady_clock::now() + timeout;
  bool all = false;
  while (!stop_requested() && !all && std::chrono::steady_clock::now() < until) {
    all = has_all(state.matched_participants(), state_readers()) &&
          has_all(target.matched_participants(), target_readers());
    // Woken by the next match (or after 100 ms): the names are asked again.
    if (!all) state.wait_for_readers(state.matched() + 1, std::chrono::milliseconds(100));
  }
  if (all || stop_requested()) return "";
  const auto names = state.matched_participants();
  const bool loop_can_run = std::count(names.begin(), names.end(), "auv_guidance") > 0 &&
                            std::count(names.begin(), names.end(), "auv_mpc") > 0;
  const std::string seconds = std::to_string(timeout.count() / 1000);
  if (!loop_can_run) return "start-up: the loop's readers are not all there after " + seconds + " s: " + text();
  if (warning)
    *warning =
        "start-up: not every reader is there after " + seconds + " s; flying anyway, since the loop can run: " + text();
  return "";
}

std::string VehicleSideGuard::flight_in_progress(std::chrono::milliseconds timeout, std::chrono::milliseconds window,
                                                 bool with_recorder) {
  // Readers of their own, like the recorder's (no deadline, deep history): this is a look, not a loop.
  dds::Signal signal;
  dds::Reader<msg::HeadingReference> refs(participant_, signal, "recorder_reader");
  dds::Reader<msg::RudderCommand> rudders(participant_, signal, "recorder_reader");
  dds::Reader<msg::VehicleState> states(participant_, signal, "recorder_reader");
  // The recorder outlives a restart of all the others: its last counters (transient local) say
  // which tick it has written, unless they are its final figures (that flight is over). A site's
  // DDS-Security permissions may not let this process read them: then it is said, and not asked.
  std::optional<dds::Reader<msg::ProcessCounters>> counters;
  try {
    counters.emplace(participant_, signal);
  } catch (const dds::DdsError& e) {
    std::cerr << "auv: cannot read auv/counters (" << e.what()
              << "); whether the recorder holds a flight in progress is not asked" << std::endl;
    with_recorder = false;
  }
  // Guidance's and the MPC's writers, by name: another writer of the topics is not them.
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!stop_requested() && std::chrono::steady_clock::now() < until &&
         (!has_all(refs.matched_participants(), {"auv_guidance"}) ||
          !has_all(rudders.matched_participants(), {"auv_mpc"}) ||
          (with_recorder && !has_all(counters->matched_participants(), {"auv_recorder"}))))
    signal.wait_until(std::min(until, std::chrono::steady_clock::now() + std::chrono::milliseconds(50)));
  const auto listen_until = std::chrono::steady_clock::now() + window;
  std::uint64_t ref_seq = 0, rudder_seq = 0, state_seq = 0, recorded_seq = 0;
  std::string state_writer;
  // Only this vehicle's guidance and MPC hold its flight: another writer's samples say nothing.
  AnnouncedWriters guidance(participant_, {"auv_guidance"}, vehicle_id_), mpc(participant_, {"auv_mpc"}, vehicle_id_),
      vehicle_side(participant_, AnnouncedWriters::vehicle_sides(), vehicle_id_),
      recorder(participant_, {"auv_recorder"}, vehicle_id_);
  while (!stop_requested()) {
    while (auto c = counters ? counters->take_sample() : std::nullopt)
      if (c->msg.vehicle_id() == vehicle_id_ && c->msg.source() == "auv_recorder" && !c->msg.final_figures() &&
          recorder.admits(c->writer))
        recorded_seq = std::max<std::uint64_t>(recorded_seq, c->msg.seq());
    while (auto r = refs.take_sample())
      if (r->msg.vehicle_id() == vehicle_id_ && r->msg.seq() > ref_seq && guidance.admits(r->writer))
        ref_seq = r->msg.seq();
    while (auto u = rudders.take_sample())
      if (u->msg.vehicle_id() == vehicle_id_ && u->msg.seq() > rudder_seq && mpc.admits(u->writer))
        rudder_seq = u->msg.seq();
    while (auto s = states.take_sample())
      if (s->msg.vehicle_id() == vehicle_id_ && vehicle_side.admits(s->writer)) {
        state_seq = std::max<std::uint64_t>(state_seq, s->msg.seq() + 1);
        state_writer = participant_.peer_name(dds::participant_of(s->writer));
      }
    const auto now = std::chrono::steady_clock::now();
    if (now >= listen_until) break;
    signal.wait_until(listen_until);
  }
  if (ref_seq == 0 && rudder_seq == 0 && state_seq == 0 && recorded_seq == 0) return "";
  std::ostringstream o;
  o << "a flight of vehicle " << vehicle_id_ << " is in progress:";
  if (state_seq > 0) o << " " << state_writer << " writes its state (tick " << state_seq - 1 << ");";
  if (ref_seq > 0) o << " guidance has answered tick " << ref_seq << ";";
  if (rudder_seq > 0) o << " the MPC has answered tick " << rudder_seq << ";";
  if (recorded_seq > 0) o << " the recorder has written up to tick " << recorded_seq << ";";
  std::string text = o.str();
  text.pop_back();
  return text;
}

bool restarted_plant_refuses(dds::Participant& participant, Health& health, const std::string& program,
                             std::uint32_t vehicle_id, std::chrono::milliseconds timeout, bool with_recorder,
                             const ExpectedPeers& expected) {
  VehicleSideGuard guard(participant, vehicle_id);
  const std::string in_progress = guard.flight_in_progress(timeout, std::chrono::milliseconds(150), with_recorder);
  if (guard.refuse(program, expected)) return true;
  if (in_progress.empty()) return false;
  std::cerr << program << ": refusing to start: " << in_progress << std::endl;
  health.abort(0, "restart_refused",
               "a restarted " + program + " refused to fly vehicle " + std::to_string(vehicle_id) +
                   " again from tick 0 (" + in_progress + "); the simulated vehicle's state was lost with the plant");
  health.flush(std::chrono::seconds(2));
  return true;
}

}  // namespace auv

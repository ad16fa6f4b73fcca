// auv_recorder: subscribes to every topic of one vehicle and writes its mission log. The rules
// (which samples make a row, when it is final, what is a discontinuity or a stall) are the
// TickAssembler's; this node moves samples in and rows, events and metrics out, and decides how the
// mission ended: its goal reached, its ticks run out, or aborted, with the reason.
#include <sys/stat.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>

#include "auv/common/angles.hpp"
#include "auv/common/health.hpp"
#include "auv/common/node.hpp"
#include "auv/common/runtime.hpp"
#include "auv/common/vehicle_side.hpp"
#include "mission_log.hpp"
#include "tick_assembler.hpp"
#include "recorder_info.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
namespace rec = auv::recorder;

// Between notifications, drain anyway this often: the first sample of a run sometimes comes with no
// listener notification (seen as tick 0 taken at the next periodic drain), and this bounds that.
constexpr auto kFallbackPeriod = std::chrono::milliseconds(10);

double seconds_now() { return 1e-9 * static_cast<double>(auv::monotonic_ns()); }

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = auv::recorder_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  const auv::NodeSetup setup = auv::setup_node(cli, info.name);
  const auv::MissionConfig& mission = setup.mission;
  if (cli.flag("preflight")) {
    // Before a launch: is this vehicle already served on the domain (another launch of it)?
    auv::install_stop_handlers();
    try {
      auv::dds::DdsOptions dds = setup.dds;
      dds.user_data = auv::announce("auv_preflight", mission.vehicle_id);
      auv::dds::Participant participant(dds, "auv_recorder");  // its identity, under DDS-Security
      // Discovery on one host answers in milliseconds, but a loaded machine can take longer: look
      // for up to 1 s, and stop as soon as the vehicle is seen served.
      auv::dds::Signal signal;
      std::string served;
      const auto until = Clock::now() + 1s;
      while (served.empty() && Clock::now() < until && !auv::stop_requested()) {
        signal.wait_until(Clock::now() + 100ms);
        for (const char* program : {"auv_plant", "auv_bridge", "auv_guidance", "auv_mpc"}) {
          const std::string who = auv::earlier_peer(participant, mission.vehicle_id, {program});
          if (!who.empty()) served += (served.empty() ? "" : ", ") + who;
        }
      }
      if (served.empty()) return auv::kExitOk;
      std::cerr << "auv_recorder: preflight: vehicle " << mission.vehicle_id << " is already served on DDS domain "
                << setup.dds.domain_id << " by " << served << "; one vehicle has one set of processes" << std::endl;
      return 5;
    } catch (const std::exception& e) {
      std::cerr << "auv_recorder: preflight: " << e.what() << std::endl;
      return auv::kExitFailure;
    }
  }
  const auto out = cli.value("out");
  if (!out) cli.usage_error("--out DIR is required");
  if (mkdir(out->c_str(), 0755) != 0 && errno != EEXIST) {
    std::cerr << "auv_recorder: cannot create " << *out << ": " << std::strerror(errno) << "\n";
    return auv::kExitFailure;
  }
  const bool progress = cli.flag("progress");
  auv::install_stop_handlers();
  rec::MissionOutcome outcome;
  try {
    {
      std::ifstream src(mission.file);
      std::ostringstream text;
      text << src.rdbuf();
      auv::write_file_atomically(*out + "/mission.yaml", text.str());
    }
    rec::MissionLog log(mission, *out);
    log.write_metrics(outcome, 0);
    auv::dds::Participant participant(setup.dds, "auv_recorder");
    auv::dds::Signal signal;
    const char* prof = "recorder_reader";
    auv::dds::Reader<auv::msg::VehicleState> state_reader(participant, signal, prof);
    auv::dds::Reader<auv::msg::TargetContact> target_reader(participant, signal, prof);
    auv::dds::Reader<auv::msg::HeadingReference> ref_reader(participant, signal, prof);
    auv::dds::Reader<auv::msg::RudderCommand> rudder_reader(participant, signal, prof);
    auv::dds::Reader<auv::msg::MissionEvent> event_reader(participant, signal);
    auv::dds::Reader<auv::msg::ProcessCounters> counters_reader(participant, signal);
    auv::Health health(participant, info.name, mission.vehicle_id, mission.sample_period_s);
    rec::TickAssembler assembler(rec::assembler_params(
        mission, std::chrono::duration<double>(setup.startup_timeout).count()));

    auto last_metrics = Clock::now(), last_progress = Clock::now() - 1s;
    std::optional<rec::TickRecord> last;
    auto finish = [&](rec::Outcome o, const std::string& reason) {
      if (outcome.outcome != rec::Outcome::kInProgress) return;
      outcome.outcome = o;
      outcome.reason = reason;
    };
    auto write_rows = [&](const std::vector<rec::Row>& rows) {
      for (const rec::Row& r : rows) {
        log.write(r.record, r.timing);
        last = r.record;
      }
    };
    // What this vehicle's processes wrote, each topic from the programs that write it: a sample of
    // another participant (announcing nothing, or another program) is not the flight's.
    const std::uint32_t vid = mission.vehicle_id;
    auv::AnnouncedWriters vehicle_side(participant, auv::AnnouncedWriters::vehicle_sides(), vid),
        guidance(participant, {"auv_guidance"}, vid), mpc(participant, {"auv_mpc"}, vid),
        processes(participant, auv::AnnouncedWriters::loop_processes(), vid);
    const auto counters = [&] {
      return auv::Health::Counters{{"ticks_written", log.metrics().ticks()},
                                   {"ticks_skipped", assembler.skipped()},
                                   {"discontinuities", assembler.discontinuities()},
                                   {"foreign_samples", assembler.foreign_samples()},
                                   {"samples_not_from_this_vehicle", vehicle_side.rejected() + guidance.rejected() +
                                                                         mpc.rejected() + processes.rejected()}};
    };

    // The processes' counters and events, while the mission flies and after (the final ones): an
    // abort event ends the mission, when it is still in progress.
    auto take_counters_and_events = [&] {
      while (auto s = counters_reader.take_sample())
        if (s->msg.vehicle_id() == mission.vehicle_id && processes.admits(s->writer, health, s->msg.seq(), "counters"))
          log.set_process_counters(s->msg);
      while (auto s = event_reader.take_sample()) {
        const auv::msg::MissionEvent* m = &s->msg;
        if (m->vehicle_id() != mission.vehicle_id) continue;
        if (!processes.admits(s->writer, health, m->seq(), "an event (" + m->code().to_string() + ")")) continue;
        log.write_event(*m);
        if (m->severity() == auv::msg::EVENT_ABORT) finish(rec::Outcome::kAborted, m->source().to_string() + ": " + m->text().to_string());
      }
    };

    try {
      while (outcome.outcome == rec::Outcome::kInProgress) {
        if (auv::stop_requested()) {
          finish(rec::Outcome::kAborted, "the recorder was stopped (SIGINT/SIGTERM) before the mission's end");
          break;
        }
        signal.wait_until(Clock::now() + kFallbackPeriod);
        const std::int64_t now_ns = auv::monotonic_ns();
        const double now_s = seconds_now();
        while (auto m = state_reader.take_sample())
          if (vehicle_side.admits(m->writer, health, m->msg.seq(), "a state"))
            assembler.on_state(m->msg, auv::dds::writer_id(m->writer), now_s, now_ns);
        while (auto m = target_reader.take_sample())
          if (vehicle_side.admits(m->writer, health, m->msg.seq(), "a target contact")) assembler.on_contact(m->msg);
        while (auto m = ref_reader.take_sample())
          if (guidance.admits(m->writer, health, m->msg.seq(), "a heading reference")) assembler.on_ref(m->msg);
        while (auto m = rudder_reader.take_sample())
          if (mpc.admits(m->writer, health, m->msg.seq(), "a rudder command"))
            assembler.on_rudder(m->msg, now_ns, auv::dds::writer_id(m->writer));
        take_counters_and_events();

        write_rows(assembler.take_final_rows(now_s));
        for (std::uint64_t seq : assembler.take_skipped_announcements())
          std::cout << "auv_recorder: tick " << seq << " never completed; skipped" << std::endl;
        for (const std::string& note : assembler.take_discontinuity_notes())
          health.warn(assembler.last_seq().value_or(0), "discontinuity", note);
        for (const auto& note : log.take_limit_cycle_notes()) health.warn(assembler.last_seq().value_or(0), note.code, note.text);
        assembler.check_stall(now_s);
        if (!assembler.failure().empty()) finish(rec::Outcome::kAborted, "auv_recorder: " + assembler.failure());
        if (assembler.complete()) {
          const rec::MissionOutcome end = log.metrics().judge_end();
          finish(end.outcome, end.reason);
        }

        const auto now = Clock::now();
        if (progress && last && (now - last_progress > 200ms || assembler.complete())) {
          std::fprintf(stderr, "\r[%s] tick %llu/%llu  x %8.1f m  y %8.1f m  heading error %6.1f deg  rudder %6.1f deg ",
                       mission.name.c_str(), static_cast<unsigned long long>(last->state.seq() + 1),
                       static_cast<unsigned long long>(mission.ticks), last->state.x(), last->state.y(),
                       auv::rad2deg(auv::angle_diff(last->state.psi(), last->ref.psi_ref())),
                       auv::rad2deg(last->rudder.delta()));
          last_progress = now;
        }
        if (now - last_metrics > 1s) {
          log.write_metrics(outcome, assembler.skipped());
          health.publish_counters(assembler.last_seq().value_or(0), counters());
          last_metrics = now;
        }
      }
      // An early end keeps every tick that has a state, as it is.
      if (!assembler.complete()) write_rows(assembler.take_remaining_rows());
      // Each process publishes its final figures once it has handled the last tick (or stops): wait
      // for those, briefly, so metrics.json holds them, the recorder's own too. The once-a-second
      // ones may carry the last tick before it was answered (a realtime vehicle side's last demand
      // is up to a period later), so they do not end the wait. A process whose final figures did
      // not come is named, and marked "final": false in metrics.json.
      const std::uint64_t last_seq = last ? last->state.seq() : 0;
      const bool aborted = outcome.outcome == rec::Outcome::kAborted;
      health.publish_counters(last_seq, counters(), auv::Health::Counting::kFinal);
      const auto counters_until = Clock::now() + 2s;
      while (!log.metrics().counters_not_final(last_seq, aborted).empty() && Clock::now() < counters_until) {
        signal.wait_until(Clock::now() + kFallbackPeriod);
        take_counters_and_events();
      }
      for (const std::string& source : log.metrics().counters_not_final(last_seq, aborted))
        std::cout << "auv_recorder: metrics.json: the counters of " << source
                  << " are not its final figures (none came within 2 s of the end)" << std::endl;
      log.write_metrics(outcome, assembler.skipped());
    } catch (const auv::StorageError& e) {
      // The disk is full (or failing): what is on it is whole, and the person running the mission
      // must hear why it ends. metrics.json keeps its last complete version.
      const std::string why = std::string("storage: ") + e.what() + "; the log ends with its last whole row (tick " +
                              (last ? std::to_string(last->state.seq()) : std::string("none")) + ")";
      std::cerr << "\nauv_recorder: " << why << std::endl;
      health.abort(assembler.last_seq().value_or(0), "storage", why);
      health.flush(1s);
      return rec::kExitAborted;
    }
    health.publish_counters(assembler.last_seq().value_or(0), counters(), auv::Health::Counting::kFinal);
    if (progress) std::fprintf(stderr, "\n");
    std::cout << "auv_recorder: " << log.metrics().ticks() << " ticks written to " << *out << "; outcome "
              << rec::to_string(outcome.outcome) << ": " << outcome.reason << std::endl;
    return rec::exit_code(outcome.outcome);
  } catch (const auv::StorageError& e) {
    std::cerr << "auv_recorder: storage: " << e.what() << std::endl;
    return rec::kExitAborted;
  } catch (const std::exception& e) {
    std::cerr << "auv_recorder: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

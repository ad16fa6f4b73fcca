// auv_recorder: subscribes to every topic of one vehicle and writes its mission log. The rules
// (which samples make a row, when it is final, what is a discontinuity or a stall) are the
// TickAssembler's, how the mission ended (its goal reached, its ticks run out, or aborted, with the
// reason) MissionEnding's; this node moves samples in (SampleIntake) and rows, events, metrics and
// every sample as it came (mission.mcap) out.
#include <sys/stat.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "auv/common/health.hpp"
#include "auv/common/node.hpp"
#include "auv/common/runtime.hpp"
#include "mission_log.hpp"
#include "mission_mcap.hpp"
#include "recorder_info.hpp"
#include "recorder_intake.hpp"
#include "recorder_logic.hpp"
#include "tick_assembler.hpp"

namespace {

namespace rec = auv::recorder;
using namespace std::chrono_literals;

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = auv::recorder_info();
  const auv::CommandLine cli(info, argc, argv, 1, 1);
  const auv::NodeSetup setup = auv::setup_node(cli, info.name);
  const auv::MissionConfig& mission = setup.mission;
  if (cli.flag("preflight")) return rec::preflight(setup);
  const auto out = cli.value("out");
  if (!out) cli.usage_error("--out DIR is required");
  if (const std::string why = auv::prepare_results_folder(*out, cli.flag("replace")); !why.empty()) {
    std::cerr << "auv_recorder: " << why << "\n";
    return auv::kExitUsage;
  }
  const bool progress = cli.flag("progress");
  auv::install_stop_handlers();
  rec::MissionEnding ending;
  try {
    rec::keep_mission_file(mission, *out);
    rec::MissionLog log(mission, *out);
    rec::MissionRecording recording(*out + "/mission.mcap");  // finished by its destructor on any early end
    log.write_metrics(ending.outcome(), 0);
    auv::dds::Participant participant(setup.dds, "auv_recorder");
    auv::dds::Signal signal;
    rec::SampleIntake intake(participant, signal, mission.vehicle_id, recording, setup.expected_peers);
    auv::Health health(participant, info.name, mission.vehicle_id, mission.sample_period_s);
    if (setup.dds.insecure_off_host) health.warn(0, "insecure", auv::insecure_text(setup.dds.participant_profile));
    rec::TickAssembler assembler(
        rec::assembler_params(mission, std::chrono::duration<double>(setup.startup_timeout).count()));
    rec::Periodic metrics_due(1.0, auv::monotonic_s()), progress_due(0.2, auv::monotonic_s() - 1.0);
    std::optional<rec::TickRecord> last;
    auto write_rows = [&](const std::vector<rec::Row>& rows) {
      for (const rec::Row& r : rows) {
        log.write(r.record, r.timing);
        last = r.record;
      }
    };
    const auto counters = [&] { return rec::recorder_counters(log.metrics(), assembler, intake.rejected()); };

    try {
      while (ending.in_progress()) {
        if (auv::stop_requested()) {
          ending.stopped();
          break;
        }
        signal.wait_until(std::chrono::steady_clock::now() + rec::kFallbackPeriod);
        const std::int64_t now_ns = auv::monotonic_ns();
        const double now_s = auv::monotonic_s();
        intake.take_flight(assembler, health, now_s, now_ns);
        intake.take_reports(log, health, ending);

        write_rows(assembler.take_final_rows(now_s));
        for (std::uint64_t seq : assembler.take_skipped_announcements())
          std::cout << "auv_recorder: tick " << seq << " never completed; skipped" << std::endl;
        for (const std::string& note : assembler.take_discontinuity_notes())
          health.warn(assembler.last_seq().value_or(0), "discontinuity", note);
        for (const auto& note : log.take_limit_cycle_notes())
          health.warn(assembler.last_seq().value_or(0), note.code, note.text);
        assembler.check_stall(now_s);
        ending.after_step(assembler, log.metrics());

        const double now = auv::monotonic_s();
        if (progress && last && progress_due.due(now, assembler.complete()))
          std::fputs(rec::progress_line(mission, *last).c_str(), stderr);
        if (metrics_due.due(now)) {
          log.write_metrics(ending.outcome(), assembler.skipped());
          recording.flush();
          health.publish_counters(assembler.last_seq().value_or(0), counters());
        }
      }
      // An early end keeps every tick that has a state, as it is. Then the processes' final
      // figures, the recorder's own too, before the last metrics.json.
      if (!assembler.complete()) {
        if (assembler.failure().empty()) intake.drain_flight(assembler, health, signal, 250ms);
        write_rows(assembler.take_remaining_rows());
      }
      const std::uint64_t last_seq = last ? last->state.seq() : 0;
      health.publish_counters(last_seq, counters(), auv::Health::Counting::kFinal);
      intake.wait_for_final_counters(log, health, ending, signal, last_seq);
      log.write_final_metrics(ending.outcome(), assembler.skipped());
      recording.finish();
    } catch (const auv::StorageError& e) {
      // The disk is full (or failing): what is on it is whole, and the person running the mission
      // must hear why it ends. metrics.json keeps its last complete version.
      const std::string why = std::string("storage: ") + e.what() + "; the log ends with its last whole row (tick " +
                              (last ? std::to_string(last->state.seq()) : std::string("none")) + ")";
      std::cerr << "\nauv_recorder: " << why << std::endl;
      health.abort(assembler.last_seq().value_or(0), "storage", why);
      try {
        rec::MissionOutcome aborted;
        aborted.outcome = rec::Outcome::kAborted;
        aborted.reason = "auv_recorder: " + why;
        log.write_final_metrics(aborted, assembler.skipped());
      } catch (const auv::StorageError& again) {
        std::cerr << "auv_recorder: the last metrics.json could not be written either: " << again.what() << std::endl;
      }
      health.flush(1s);
      return rec::kExitAborted;
    }
    health.publish_counters(assembler.last_seq().value_or(0), counters(), auv::Health::Counting::kFinal);
    if (progress) std::fprintf(stderr, "\n");
    std::cout << "auv_recorder: " << log.metrics().ticks() << " ticks written to " << *out << "; outcome "
              << rec::to_string(ending.outcome().outcome) << ": " << ending.outcome().reason << std::endl;
    return rec::exit_code(ending.outcome().outcome);
  } catch (const auv::StorageError& e) {
    std::cerr << "auv_recorder: storage: " << e.what() << std::endl;
    return rec::kExitAborted;
  } catch (const std::exception& e) {
    std::cerr << "auv_recorder: " << e.what() << std::endl;
    return auv::kExitFailure;
  }
}

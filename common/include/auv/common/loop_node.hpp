// What every DDS process of the loop repeats around its own rules: its participant and its health
// (events, counters), readers whose samples count only from the vehicle's own processes, how it
// ends a mission, and how it ends its run (the last counters out, every reader caught up). With it
// a main holds its rules and nothing else; the rules themselves live in the *_logic objects.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "auv/common/cli.hpp"
#include "auv/common/dds.hpp"
#include "auv/common/health.hpp"
#include "auv/common/node.hpp"
#include "auv/common/note.hpp"
#include "auv/common/vehicle_side.hpp"

namespace auv {

class LoopNode {
 public:
  LoopNode(const NodeSetup& setup, const std::string& program)
      : setup_(setup),
        program_(program),
        participant_(setup.dds, program),
        health_(participant_, program, setup.mission.vehicle_id, setup.mission.sample_period_s) {
    if (setup.dds.insecure_off_host) health_.warn(0, "insecure", insecure_text(setup.dds.participant_profile));
  }
  LoopNode(const LoopNode&) = delete;
  LoopNode& operator=(const LoopNode&) = delete;

  const NodeSetup& setup() const { return setup_; }
  const MissionConfig& mission() const { return setup_.mission; }
  const std::string& program() const { return program_; }
  dds::Participant& participant() { return participant_; }
  Health& health() { return health_; }
  dds::Signal& signal() { return signal_; }

  // Ends the mission with the note's reason, heard by the recorder before this process is gone.
  int abort(const Note& why) {
    health_.say(why);
    health_.flush(std::chrono::seconds(2));
    return kExitAborted;
  }
  // After a step of an answering process (guidance, the MPC): what it took and what it decided
  // said, its counters published (periodically, and at once when due says so).
  void report(const Notes& taken, const Notes& decided, std::uint64_t seq, const Counters& counters, CountersDue due) {
    health_.say(taken);
    health_.say(decided);
    health_.publish_counters(seq, counters);
    if (due != CountersDue::kPeriodic) health_.publish_counters(seq, counters, due);
  }
  // The end of a run: the final counters, then every reader of the writers (what: their topics,
  // for the line when one lags) acknowledges what was written, then the events and counters.
  // Bounded: a reader of a process that is gone stays matched until its participant lease expires.
  template <typename... W>
  void finish(std::uint64_t seq, const Counters& counters, const std::string& what, W&... writers) {
    health_.publish_counters(seq, counters, Health::Counting::kFinal);
    if (!dds::flush_writers(std::chrono::seconds(2), writers...))
      std::cerr << program_ << ": a reader of " << what << " had not acknowledged the last samples within 2 s"
                << std::endl;
    health_.flush(std::chrono::seconds(1));
  }

 private:
  const NodeSetup& setup_;
  std::string program_;
  dds::Participant participant_;
  Health health_;
  dds::Signal signal_;
};

// A reader of one topic whose samples count only from this vehicle's processes that write it
// (AnnouncedWriters): another writer's are dropped, counted (rejected()) and said on health.
template <typename Msg>
class AdmittedReader {
 public:
  using Sample = typename dds::Reader<Msg>::Sample;
  // what: how a dropped sample is named in the warning ("a rudder command").
  AdmittedReader(LoopNode& node, std::vector<std::string> programs, std::function<std::string(const Msg&)> what)
      : health_(node.health()),
        reader_(node.participant(), node.signal()),
        admitted_(node.participant(), std::move(programs), node.mission().vehicle_id, "", node.setup().expected_peers),
        what_(std::move(what)) {}
  AdmittedReader(LoopNode& node, std::vector<std::string> programs, const char* what)
      : AdmittedReader(node, std::move(programs), [what](const Msg&) { return std::string(what); }) {}

  // The next sample of an admitted writer, oldest first; nullopt when none is left.
  std::optional<Sample> take() {
    while (auto s = reader_.take_sample())
      if (admitted_.admits(s->writer, health_, s->msg.seq(), what_(s->msg))) return s;
    return std::nullopt;
  }
  dds::Reader<Msg>& reader() { return reader_; }
  const dds::Reader<Msg>& reader() const { return reader_; }
  std::uint64_t rejected() const { return admitted_.rejected(); }

 private:
  Health& health_;
  dds::Reader<Msg> reader_;
  AnnouncedWriters admitted_;
  std::function<std::string(const Msg&)> what_;
};

}  // namespace auv

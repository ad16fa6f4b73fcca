// The files of auv_replay: a recorded results folder read and checked (log.csv, mission.yaml,
// metrics.json, events.csv), the mission to replay it with, and the live guidance and MPC it
// starts as its children (stopped by their PID).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "auv/common/cli.hpp"
#include "auv/common/mission_config.hpp"
#include "auv/common/node.hpp"
#include "recorded_flight.hpp"

namespace auv::replay {

struct Recording {
  std::string dir;
  RecordedFlight flight;
  MissionConfig recorded_mission;  // its mission.yaml
  std::string recorded_outcome;    // metrics.json's outcome and reason, "" without one
};

// Reads RESULTS_DIR: log.csv (every row), mission.yaml (loaded strictly; its relative file names,
// the vehicle and yaw-model files, resolved against the folder, else against the repository's
// config/missions/ where a shipped mission's point; a resolved copy goes to scratch_dir when one is
// needed), metrics.json when there is one (its sample period and tick count agree with log.csv),
// events.csv (its header). Throws RecordingError (the file and the reason) or ConfigError.
Recording read_recording(const std::string& dir, const std::string& scratch_dir);

// The mission file to load and hand to the children: the recorded one (made loadable as above)
// or, with --mission, that file as it is.
std::string loadable_mission_file(const std::string& mission_file, const std::string& scratch_dir);

std::string read_text(const std::string& path);  // throws RecordingError naming the file

// What auv_replay reads before it touches DDS: the recording, and the mission to replay it with
// (mission_file: --mission, else the recorded one; vehicle: --vehicle, for a fleet's vehicle),
// checked against each other; the mission replayed is written to out/mission.yaml. Throws
// RecordingError or ConfigError.
struct ReplayInput {
  Recording recording;
  MissionConfig mission;
  std::string mission_file;   // as given (or RESULTS_DIR/mission.yaml)
  std::string loadable_file;  // the same, its file names resolved: what the children are given
};
ReplayInput read_replay_input(const std::string& results, const std::string& out,
                              const std::optional<std::string>& mission_file, std::optional<std::uint32_t> vehicle);

// A program this process started, stopped by its PID.
class Child {
 public:
  // Starts program with args (stdout and stderr into log), AUV_PARENT_PID set to this process, so
  // that it stops when this process dies. Throws std::runtime_error when it cannot be started.
  Child(const std::string& name, const std::string& program, const std::vector<std::string>& args,
        const std::string& log);
  ~Child() { stop(std::chrono::seconds(10)); }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  const std::string& name() const { return name_; }
  const std::string& log() const { return log_; }
  pid_t pid() const { return pid_; }
  // Its exit code once it has ended (128 + N: killed by signal N); nullopt while it runs.
  std::optional<int> exited();
  // SIGTERM, then SIGKILL after timeout; returns its exit code.
  int stop(std::chrono::milliseconds timeout);

 private:
  std::string name_, log_;
  pid_t pid_ = -1;
  std::optional<int> code_;
};

// The arguments of auv_guidance and auv_mpc: the mission file, this domain, QoS and vehicle.
std::vector<std::string> loop_args(const CommandLine& cli, const NodeSetup& setup, const std::string& mission_file);
// auv_guidance and auv_mpc started with args (their logs in logs_dir/<name>.log).
std::vector<std::unique_ptr<Child>> start_loop(const std::vector<std::string>& args, const std::string& logs_dir);

// Where a sibling program is: beside this executable (an installed tree), or in its build folder
// build/services/<folder>/<name>. "" when neither exists.
std::string sibling_program(const std::string& name, const std::string& folder);

// The last lines of a file, for a message ("" when it cannot be read).
std::string tail_lines(const std::string& path, std::size_t lines);

}  // namespace auv::replay

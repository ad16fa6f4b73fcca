#include "recording_files.hpp"

#include "auv/common/config_dir.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

#include "auv/common/config_reader.hpp"
#include "auv/common/runtime.hpp"

namespace auv::replay {

std::string read_text(const std::string& path) {
  if (const std::string why = unreadable_file_reason(path); !why.empty()) throw RecordingError(path, 0, why);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) throw RecordingError(path, 0, "cannot be read");
  return text.str();
}

namespace {

bool readable(const std::string& path) { return unreadable_file_reason(path).empty(); }
std::string directory_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

// A relative file name of the mission (a scalar at node[key]) that does not resolve beside the
// file but does in the shipped config/missions/ (config_dir()): made absolute. True when it changed.
bool resolve(YAML::Node node, const std::string& key, const std::string& dir) {
  if (!node.IsMap() || !node[key] || !node[key].IsScalar()) return false;
  const std::string p = node[key].as<std::string>();
  if (p.empty() || p.front() == '/' || readable(dir + "/" + p)) return false;
  const std::string shipped = config_dir() + "/missions/" + p;
  if (!readable(shipped)) return false;  // the loader names it
  node[key] = shipped;
  return true;
}

}  // namespace

std::string loadable_mission_file(const std::string& mission_file, const std::string& scratch_dir) {
  YAML::Node root = load_yaml_file(mission_file);
  const std::string dir = directory_of(mission_file);
  bool changed = resolve(root, "vehicle", dir);
  if (root.IsMap() && root["mpc"]) {
    changed = resolve(root["mpc"], "model", dir) || changed;
    if (root["mpc"]["model_schedule"] && root["mpc"]["model_schedule"].IsSequence())
      for (YAML::Node entry : root["mpc"]["model_schedule"]) changed = resolve(entry, "model", dir) || changed;
  }
  if (!changed) return mission_file;
  YAML::Emitter out;
  out << root;
  std::filesystem::create_directories(scratch_dir);
  const std::string resolved = scratch_dir + "/mission.resolved.yaml";
  write_file_atomically(resolved, std::string("# ") + mission_file +
                                      " with its file names resolved (written by auv_replay)\n" + out.c_str() + "\n");
  return resolved;
}

Recording read_recording(const std::string& dir, const std::string& scratch_dir) {
  struct stat st {};
  if (stat(dir.c_str(), &st) != 0)
    throw RecordingError(dir, 0, std::string("no such results folder: ") + std::strerror(errno));
  if (!S_ISDIR(st.st_mode)) throw RecordingError(dir, 0, "not a folder (give the results folder of a flight)");
  Recording r;
  r.dir = dir;
  const std::string mission_file = dir + "/mission.yaml";
  if (!readable(mission_file))
    throw RecordingError(mission_file, 0, unreadable_file_reason(mission_file) + " (the mission that flew)");
  r.recorded_mission = load_mission(loadable_mission_file(mission_file, scratch_dir));
  r.recorded_mission.file = mission_file;
  const std::string log_file = dir + "/log.csv";
  r.flight = parse_log_csv(read_text(log_file), log_file, r.recorded_mission.vehicle_id);
  const std::string metrics_file = dir + "/metrics.json";
  if (readable(metrics_file)) {
    YAML::Node m;
    try {
      m = load_yaml_file(metrics_file);  // JSON is YAML
    } catch (const ConfigError& e) {
      throw RecordingError(metrics_file, 0, "not valid JSON: " + e.reason());
    }
    try {
      if (m["sample_period_s"] &&
          std::abs(m["sample_period_s"].as<double>() - r.recorded_mission.sample_period_s) > 1e-9)
        throw RecordingError(metrics_file, 0,
                             "sample_period_s " + m["sample_period_s"].as<std::string>() + " s, but " + mission_file +
                                 " says " + field_text(r.recorded_mission.sample_period_s) + " s");
      if (m["ticks"] && m["ticks"].as<std::uint64_t>() > r.flight.ticks.size())
        throw RecordingError(metrics_file, 0,
                             "counts " + m["ticks"].as<std::string>() + " ticks, but " + log_file + " has " +
                                 std::to_string(r.flight.ticks.size()) + " rows (log.csv cut short?)");
      if (m["outcome"])
        r.recorded_outcome = m["outcome"].as<std::string>() + (m["reason"] ? ": " + m["reason"].as<std::string>() : "");
    } catch (const YAML::Exception& e) {
      throw RecordingError(metrics_file, 0, std::string("unexpected content: ") + e.what());
    }
  }
  const std::string events_file = dir + "/events.csv";
  if (readable(events_file)) {
    const std::string events = read_text(events_file);
    if (events.compare(0, events.find('\n'), recorder::MissionLog::events_header()) != 0)
      throw RecordingError(events_file, 1, "not an events.csv of this version (another header)");
  }
  return r;
}

ReplayInput read_replay_input(const std::string& results, const std::string& out,
                              const std::optional<std::string>& mission_file, std::optional<std::uint32_t> vehicle) {
  const std::string logs = out + "/logs";
  ReplayInput in;
  in.recording = read_recording(results, logs);
  in.mission_file = mission_file ? *mission_file : results + "/mission.yaml";
  in.loadable_file = loadable_mission_file(in.mission_file, logs);
  in.mission = load_mission(in.loadable_file);
  if (vehicle) in.recording.recorded_mission.vehicle_id = in.mission.vehicle_id = *vehicle;
  const std::string why = mismatch(in.recording.flight, in.recording.recorded_mission.vehicle_id, in.mission);
  if (!why.empty()) throw RecordingError(results + "/log.csv", 0, why);
  for (recorder::TickRecord& t : in.recording.flight.ticks) {
    t.state.vehicle_id(in.mission.vehicle_id);
    t.contact.vehicle_id(in.mission.vehicle_id);
  }
  std::filesystem::create_directories(logs);
  write_file_atomically(out + "/mission.yaml", read_text(in.mission_file));
  return in;
}

std::vector<std::string> loop_args(const CommandLine& cli, const NodeSetup& setup, const std::string& mission_file) {
  std::vector<std::string> args = {mission_file, "--domain", std::to_string(setup.dds.domain_id), "--without-recorder"};
  args.insert(args.end(), {"--vehicle", std::to_string(setup.mission.vehicle_id), "--startup-timeout",
                           std::to_string(setup.startup_timeout.count() / 1000)});
  for (const char* o : {"qos", "security-dir", "participant-profile"})
    if (const auto v = cli.value(o)) args.insert(args.end(), {std::string("--") + o, *v});
  if (cli.flag("insecure")) args.push_back("--insecure");  // (AUV_INSECURE reaches them in the environment)
  return args;
}

std::vector<std::unique_ptr<Child>> start_loop(const std::vector<std::string>& args, const std::string& logs_dir) {
  std::vector<std::unique_ptr<Child>> children;
  for (const auto& [name, folder] : {std::pair{"auv_guidance", "guidance"}, std::pair{"auv_mpc", "mpc"}}) {
    const std::string program = sibling_program(name, folder);
    if (program.empty()) throw std::runtime_error(std::string("cannot find ") + name + " beside auv_replay");
    children.push_back(std::make_unique<Child>(name, program, args, logs_dir + "/" + name + ".log"));
  }
  return children;
}

Child::Child(const std::string& name, const std::string& program, const std::vector<std::string>& args,
             const std::string& log)
    : name_(name), log_(log) {
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot create " + log + ": " + std::strerror(errno));
  std::vector<std::string> argv_text = {program};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  // The environment is made before fork: the child only calls what is safe between fork and exec.
  std::vector<std::string> env_text;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "AUV_PARENT_PID=", 15) != 0) env_text.emplace_back(*e);
  env_text.push_back("AUV_PARENT_PID=" + std::to_string(getpid()));
  std::vector<char*> envp;
  for (std::string& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_ = fork();
  if (pid_ < 0) {
    ::close(fd);
    throw std::runtime_error("cannot start " + program + ": " + std::strerror(errno));
  }
  if (pid_ == 0) {  // the child: only async-signal-safe calls until exec
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    execve(program.c_str(), argv.data(), envp.data());
    _exit(127);
  }
  ::close(fd);
}

std::optional<int> Child::exited() {
  if (code_ || pid_ <= 0) return code_;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_)
    code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  return code_;
}

int Child::stop(std::chrono::milliseconds timeout) {
  if (exited() || pid_ <= 0) return code_.value_or(0);
  kill(pid_, SIGTERM);
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!exited() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (!exited()) {
    kill(pid_, SIGKILL);
    int status = 0;
    waitpid(pid_, &status, 0);
    code_ = 128 + SIGKILL;
  }
  return *code_;
}

std::string sibling_program(const std::string& name, const std::string& folder) {
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return "";
  self[n] = '\0';
  const std::string dir = directory_of(self);
  for (const std::string& p : {dir + "/" + name, dir + "/../" + folder + "/" + name})
    if (access(p.c_str(), X_OK) == 0) return p;
  return "";
}

std::string tail_lines(const std::string& path, std::size_t lines) {
  std::ifstream in(path);
  std::vector<std::string> kept;
  for (std::string line; std::getline(in, line);) {
    kept.push_back(line);
    if (kept.size() > lines) kept.erase(kept.begin());
  }
  std::string out;
  for (const std::string& l : kept) out += "    " + l + "\n";
  return out;
}

}  // namespace auv::replay

// What auv_identify writes, as text from an Identification (no I/O): the report on standard
// output, the model file in the format of config/models/*.yaml, and its produced_by line: the
// command as run, with paths that name nothing of this machine.
#pragma once

#include <string>

#include "auv/common/mission_config.hpp"
#include "identification.hpp"

namespace auv::identify {

// The report: the experiment, the fit, a..f beside the Nomoto model, step responses, validation.
std::string report_text(const MissionConfig& mission, const Identification& id);
// The model file; run_in_repository_root: which note on produced_by's paths it carries.
std::string model_file_text(const MissionConfig& mission, const Identification& id, bool run_in_repository_root);

// A path as it should appear in the file: never an absolute path of this machine. An absolute path
// is rewritten relative to cwd (with ../ where needed), so the command still reproduces the file
// when run from the same directory; without a cwd, only its file name is kept.
std::string portable_path(const std::string& path, const std::string& cwd);
// The command line as run, with portable paths (option values too), quoted where needed.
std::string command_line(int argc, const char* const* argv, const std::string& cwd);
// The directory this process runs in ("" when it cannot be told).
std::string working_directory();

std::string yaml_quoted(const std::string& s);
// A number for the model file: whole numbers as 1.0 / 0.0, others with 6 significant digits.
std::string yaml_number(double v);
// One number by a printf format ("%.3g").
std::string fmt(const char* format, double v);

}  // namespace auv::identify

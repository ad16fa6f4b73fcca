// auv_params: the mission file's parameters, from their declarations (common/src/params/), as the
// Markdown reference (docs/parameters.md), the JSON Schema (config/mission.schema.json) or the
// annotated example mission. No DDS, no files read.
#include <iostream>

#include "auv/common/cli.hpp"
#include "auv/common/config_reader.hpp"
#include "auv/common/mission_config.hpp"
#include "auv/common/params.hpp"
#include "params_docs.hpp"

namespace {

auv::ProgramInfo program_info() {
  auv::ProgramInfo p;
  p.name = "auv_params";
  p.summary = "the mission file's parameters as Markdown tables, a JSON Schema or an annotated example";
  p.usage = "auv_params --markdown | --schema | --example | --check MISSION";
  p.description =
      "Every key of a mission file is declared once (common/src/params/: type, default, range, unit,\n"
      "meaning); the loader checks files against these declarations, and this program writes them out:\n"
      "  --markdown  the reference tables, one per section (committed as docs/parameters.md)\n"
      "  --schema    a JSON Schema, draft-07, every map closed to unknown keys (committed as\n"
      "              config/mission.schema.json; editors with yaml-language-server use it through the\n"
      "              missions' first line '# yaml-language-server: $schema=../mission.schema.json')\n"
      "  --example   the annotated example mission (every program's --example)\n"
      "  --check     load MISSION (a name in config/missions/ or a path) as every program does, and\n"
      "              say whether it is valid\n"
      "The ctest ParamsDocsCurrent fails when a committed file differs from what this program writes.\n"
      "Exit codes: 0 written (--check: valid), 2 bad command line or (--check) an invalid mission.";
  p.interface =
      "auv_params uses no DDS topics.\n"
      "reads:  nothing (the declarations are compiled in); --check: MISSION and the files it names\n"
      "writes: the chosen document, on standard output\n";
  p.example = auv::example_mission_yaml();
  p.options = {{"markdown", "", "print docs/parameters.md"},
               {"schema", "", "print config/mission.schema.json"},
               {"check", "MISSION", "load MISSION strictly; print the first error (file, key, reason)"}};
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  const auv::ProgramInfo info = program_info();
  const auv::CommandLine cli(info, argc, argv, 0, 0);
  const bool markdown = cli.flag("markdown"), schema = cli.flag("schema"), check = cli.flag("check");
  if (int{markdown} + int{schema} + int{check} != 1)
    cli.usage_error("give one of --markdown, --schema, --example, --check MISSION");
  if (check) {
    const std::string path = auv::resolve_mission_path(cli, *cli.value("check"));
    try {
      auv::load_mission(path);
    } catch (const auv::ConfigError& e) {
      std::cerr << info.name << ": configuration error: " << e.what() << "\n";
      return auv::kExitConfigError;
    }
    std::cout << path << ": valid\n";
    return auv::kExitOk;
  }
  const auv::params::ParamTable& table = auv::params::mission_params();
  std::cout << (markdown ? auv::params::markdown(table) : auv::params::json_schema_text(table));
  return std::cout.good() ? auv::kExitOk : auv::kExitFailure;
}

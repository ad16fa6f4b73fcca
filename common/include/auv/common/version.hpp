// What --version prints: the CMake project version and the git revision the program was built
// from. Both are defined in version.cpp, which cmake/version.cmake generates at build time and
// rewrites only when they change (a new commit recompiles that one file and relinks).
#pragma once

namespace auv {

const char* project_version();  // "0.1.0": project(VERSION) of the top-level CMakeLists.txt
const char* git_revision();     // a short commit hash, "-dirty" with uncommitted changes; "unknown"

}  // namespace auv

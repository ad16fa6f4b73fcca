cmake_minimum_required(VERSION 3.16)
project(auv_pipeline_tracker VERSION 0.1.0 LANGUAGES CXX)

# One build for every process, tool, test and benchmark of the AUV cable tracker.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(AUV_BUILD_TESTS "Build the unit and integration tests" ON)
option(AUV_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# RelWithDebInfo at -g1 (functions and line numbers: backtraces and profiles, no local variables)
# instead of CMake's -g: about 30 % less compile time per file, the same code. A -D given for the
# flags is kept; a tree with CMake's default moves to -g1 at its next configure (a full rebuild).
if(CMAKE_CXX_FLAGS_RELWITHDEBINFO STREQUAL "-O2 -g -DNDEBUG" AND NOT AUV_SANITIZE)
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "" FORCE)
endif()
# No path of this machine in a program: __FILE__ and the debug information name the sources relative
# to the source tree (./common/src/...) and the build tree (build/...), so an installed binary does
# not carry where it was built (ctest InstallPrefixRun checks). The build tree is named first: GCC
# takes the last matching map, and the build tree usually lies inside the source tree.
add_compile_options(-ffile-prefix-map=${CMAKE_BINARY_DIR}=build -ffile-prefix-map=${CMAKE_SOURCE_DIR}=.)

# AddressSanitizer + UndefinedBehaviorSanitizer (scripts/test.sh's second pass, in build-asan/): every
# program and test, our code and the generated types; an undefined behaviour stops the process.
option(AUV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(AUV_SANITIZE)
  # -O1 -g1: what ASan's own documentation runs with, and about half the compile time of -O2 -g.
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG" CACHE STRING "" FORCE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # every JSON the programs write (Debian nlohmann-json3-dev)

# The tests (and the build's own generators) read the repository's files through this path. The
# programs never see it: they find config/ beside their install prefix (common/src/config_dir.cpp),
# and the build tree mirrors that layout with build/share/auv/config, a link to the source's config/.
set(AUV_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/auv)
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/config ${CMAKE_BINARY_DIR}/share/auv/config SYMBOLIC)

add_subdirectory(idl)
add_subdirectory(common)

# --version: "auv_plant 0.1.0 (git 1a2b3c4d5e6f)". cmake/version.cmake runs on every build and
# rewrites version.cpp only when the version or the revision changed: a new commit recompiles that
# file alone (and relinks), an unchanged tree nothing. Written at configure time too, so it exists.
set(AUV_VERSION_CPP ${CMAKE_BINARY_DIR}/generated/version.cpp)
set(AUV_VERSION_ARGS -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DVERSION=${PROJECT_VERSION} -DOUT=${AUV_VERSION_CPP}
                     -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${AUV_VERSION_ARGS})
add_custom_target(auv_version_stamp COMMAND ${CMAKE_COMMAND} ${AUV_VERSION_ARGS} BYPRODUCTS ${AUV_VERSION_CPP}
                  COMMENT "")
add_library(auv_version STATIC ${AUV_VERSION_CPP})
add_dependencies(auv_version auv_version_stamp)
target_include_directories(auv_version PRIVATE ${CMAKE_SOURCE_DIR}/common/include)
# Every program links auv_common, whose CommandLine prints --help and --version and whose JSON
# writers use nlohmann_json (header only).
target_link_libraries(auv_common PUBLIC auv_version nlohmann_json::nlohmann_json)
add_subdirectory(services)
# auv_echo's core (no auv_common of its own) writes JSON with auv/common/json.hpp.
if(TARGET auv_echo_core)
  target_link_libraries(auv_echo_core PUBLIC auv_common)
endif()

if(AUV_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# cmake --install, and cpack -G DEB: the programs, config/, the launcher, the systemd units.
include(cmake/install.cmake)

if(AUV_BUILD_TESTS)
  enable_testing()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
    add_subdirectory(tests)
  endif()
endif()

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

# Tools and scripts find the repository's config/ through this path (the build tree is not installed).
set(AUV_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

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

if(AUV_BUILD_TESTS)
  enable_testing()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
    add_subdirectory(tests)
  endif()
endif()

# Unit tests: every tests/unit/<name>_test.cpp is one GoogleTest executable, linked with every core
# library (each registers itself in the AUV_CORE_LIBS property), and registered with ctest per test.
find_package(GTest REQUIRED)
include(GoogleTest)
get_property(core_libs GLOBAL PROPERTY AUV_CORE_LIBS)

file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
foreach(src ${unit_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ${core_libs} auv_dds GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE AUV_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             AUV_SOURCE_DIR="${AUV_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
endforeach()

add_subdirectory(integration)

# The documentation's rules: README.md at most 300 lines, every relative link (and heading anchor) in
# README.md and docs/*.md resolves, no issue numbers (tests/docs_check.py). Skipped where the tree
# has no documentation (the tests' container: .dockerignore).
add_test(NAME DocsCheck COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs_check.py --root ${AUV_SOURCE_DIR})
set_tests_properties(DocsCheck PROPERTIES LABELS unit TIMEOUT 60 SKIP_RETURN_CODE 77)

# The parameter declarations (common/src/params/): their committed outputs are current, and the
# shipped missions are valid against the schema (Debian's python3-jsonschema). Cheap: label unit.
add_test(NAME ParamsDocsCurrent
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/params/check_generated_current.py
                 --build-dir ${CMAKE_BINARY_DIR} --source-dir ${CMAKE_SOURCE_DIR})
add_test(NAME MissionSchema
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/params/test_mission_schema.py
                 --build-dir ${CMAKE_BINARY_DIR} --source-dir ${CMAKE_SOURCE_DIR})
set_tests_properties(ParamsDocsCurrent MissionSchema PROPERTIES LABELS unit TIMEOUT 60)

# Every program's --help, --interface, --example and --version (tests/unit/program_cli_test.py).
set(auv_cli_programs "")
foreach(t auv_bridge auv_echo auv_guidance auv_identify auv_loop_analysis auv_monitor auv_mpc auv_params auv_plant
          auv_recorder auv_replay auv_sim auv_vehicle_emulator)
  if(TARGET ${t})
    list(APPEND auv_cli_programs $<TARGET_FILE:${t}>)
  endif()
endforeach()
add_test(NAME ProgramCli
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/program_cli_test.py
                 --source-dir ${CMAKE_SOURCE_DIR} --build-dir ${CMAKE_BINARY_DIR} ${auv_cli_programs})
set_tests_properties(ProgramCli PROPERTIES LABELS unit TIMEOUT 120)

# The C++ sources keep .clang-format's layout (tests/format_check.sh; skipped without clang-format).
add_test(NAME FormatCheck COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/format_check.sh ${AUV_SOURCE_DIR})
set_tests_properties(FormatCheck PROPERTIES LABELS unit TIMEOUT 120 SKIP_RETURN_CODE 77)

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
  target_compile_definitions(${name} PRIVATE AUV_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
endforeach()

add_subdirectory(integration)

# Every program's --help, --interface, --example and --version (tests/unit/program_cli_test.py).
set(auv_cli_programs "")
foreach(t auv_bridge auv_echo auv_guidance auv_identify auv_loop_analysis auv_monitor auv_mpc auv_plant
          auv_recorder auv_sim auv_vehicle_emulator)
  if(TARGET ${t})
    list(APPEND auv_cli_programs $<TARGET_FILE:${t}>)
  endif()
endforeach()
add_test(NAME ProgramCli
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/unit/program_cli_test.py
                 --source-dir ${CMAKE_SOURCE_DIR} --build-dir ${CMAKE_BINARY_DIR} ${auv_cli_programs})
set_tests_properties(ProgramCli PROPERTIES LABELS unit TIMEOUT 120)

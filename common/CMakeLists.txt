# auv_common: config, angles, CLI, clocks, random numbers. No DDS, so the algorithm cores can use it.
add_library(auv_common STATIC
  src/config_reader.cpp
  src/mission_config.cpp
  src/lateral_model.cpp
  src/cli.cpp
  src/config_dir.cpp
  src/runtime.cpp
  src/mcap_writer.cpp  # the MCAP file format (std::ostream only): auv_recorder's mission.mcap
  # The mission file's parameters, declared once per section; the loader, --example, the docs and
  # the JSON Schema are made from them.
  src/params/param_table.cpp
  src/params/mission_params.cpp
  src/params/plant_params.cpp
  src/params/goal_params.cpp
  src/params/guidance_params.cpp
  src/params/mpc_params.cpp
  src/params/example_mission.cpp)
target_include_directories(auv_common PUBLIC include)
target_link_libraries(auv_common PUBLIC yaml-cpp Eigen3::Eigen Threads::Threads)

# auv_dds: participant / reader / writer helpers over the generated topic types.
add_library(auv_dds STATIC src/dds.cpp src/node.cpp src/health.cpp src/vehicle_side.cpp src/tool.cpp)
target_include_directories(auv_dds PUBLIC include)
# OpenSSL: under DDS-Security a peer's certificate subject is checked against its GUID (dds.cpp).
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
target_link_libraries(auv_dds PUBLIC auv_common auv_msgs fastrtps fastcdr PRIVATE OpenSSL::Crypto)

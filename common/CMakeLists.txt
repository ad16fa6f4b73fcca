# auv_common: config, angles, CLI, clocks, random numbers. No DDS, so the algorithm cores can use it.
set(AUV_EXAMPLE_MISSION ${AUV_SOURCE_DIR}/config/missions/cable_tracking.yaml)
set(AUV_EXAMPLE_INC ${CMAKE_CURRENT_BINARY_DIR}/generated/example_mission.inc)
add_custom_command(
  OUTPUT ${AUV_EXAMPLE_INC}
  COMMAND ${CMAKE_COMMAND} -DIN=${AUV_EXAMPLE_MISSION} -DOUT=${AUV_EXAMPLE_INC}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  DEPENDS ${AUV_EXAMPLE_MISSION} ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
  COMMENT "Embedding the annotated default mission for --example")

add_library(auv_common STATIC
  src/config_reader.cpp
  src/mission_config.cpp
  src/lateral_model.cpp
  src/cli.cpp
  src/runtime.cpp
  ${AUV_EXAMPLE_INC})
target_include_directories(auv_common PUBLIC include PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(auv_common PUBLIC AUV_SOURCE_DIR="${AUV_SOURCE_DIR}")
target_link_libraries(auv_common PUBLIC yaml-cpp Eigen3::Eigen Threads::Threads)

# auv_dds: participant / reader / writer helpers over the generated topic types.
add_library(auv_dds STATIC src/dds.cpp src/node.cpp src/health.cpp src/vehicle_side.cpp src/tool.cpp)
target_include_directories(auv_dds PUBLIC include)
target_link_libraries(auv_dds PUBLIC auv_common auv_msgs fastrtps fastcdr)

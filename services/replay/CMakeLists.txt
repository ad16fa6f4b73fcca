add_library(auv_replay_core STATIC recorded_flight.cpp replay_compare.cpp replay_logic.cpp)
target_include_directories(auv_replay_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(auv_replay_core PUBLIC auv_recorder_core auv_common auv_msg_types)

add_executable(auv_replay main.cpp replay_info.cpp recording_files.cpp)
target_link_libraries(auv_replay PRIVATE auv_replay_core auv_plant_core auv_dds)

set_property(GLOBAL APPEND PROPERTY AUV_CORE_LIBS auv_replay_core)

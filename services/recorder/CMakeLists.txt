add_library(auv_recorder_core STATIC mission_log.cpp oscillation.cpp tick_assembler.cpp recorder_logic.cpp)
target_include_directories(auv_recorder_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(auv_recorder_core PUBLIC auv_common auv_msg_types)

add_executable(auv_recorder main.cpp recorder_info.cpp recorder_intake.cpp)
target_link_libraries(auv_recorder PRIVATE auv_recorder_core auv_dds)

set_property(GLOBAL APPEND PROPERTY AUV_CORE_LIBS auv_recorder_core)

# mission.mcap's schemas: the text of idl/auv_msgs.idl, built into the recorder (kTopicTypesIdl).
set(auv_idl_inc ${CMAKE_CURRENT_BINARY_DIR}/generated/auv_msgs_idl.inc)
add_custom_command(
  OUTPUT ${auv_idl_inc}
  COMMAND ${CMAKE_COMMAND} -DIN=${AUV_SOURCE_DIR}/idl/auv_msgs.idl -DOUT=${auv_idl_inc} -DNAME=kTopicTypesIdl
          -P ${AUV_SOURCE_DIR}/common/embed_text.cmake
  DEPENDS ${AUV_SOURCE_DIR}/idl/auv_msgs.idl ${AUV_SOURCE_DIR}/common/embed_text.cmake
  COMMENT "Embedding idl/auv_msgs.idl for mission.mcap")

add_library(auv_recorder_core STATIC mission_log.cpp mission_mcap.cpp oscillation.cpp tick_assembler.cpp
                                     recorder_logic.cpp ${auv_idl_inc})
target_include_directories(auv_recorder_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(auv_recorder_core PUBLIC auv_common auv_msg_types)

add_executable(auv_recorder main.cpp recorder_info.cpp recorder_intake.cpp)
target_link_libraries(auv_recorder PRIVATE auv_recorder_core auv_dds)

set_property(GLOBAL APPEND PROPERTY AUV_CORE_LIBS auv_recorder_core)

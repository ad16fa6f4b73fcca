# auv_echo: the sample formatter and the endpoint-matching rules (no DDS), and the thin node.
add_library(auv_echo_core STATIC sample_format.cpp endpoint_match.cpp)
target_include_directories(auv_echo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(auv_echo_core PUBLIC auv_msg_types)

add_executable(auv_echo main.cpp echo_info.cpp)
target_link_libraries(auv_echo PRIVATE auv_echo_core auv_dds)

set_property(GLOBAL APPEND PROPERTY AUV_CORE_LIBS auv_echo_core)

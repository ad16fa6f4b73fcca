# auv_echo: the sample formatter, the endpoint-matching rules and what a run asks for (no DDS), and the
# thin node: its topic reader and printer (topic_echo), its discovery listing (discovery_list).
add_library(auv_echo_core STATIC sample_format.cpp endpoint_match.cpp echo_request.cpp)
target_include_directories(auv_echo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(auv_echo_core PUBLIC auv_msg_types)

add_executable(auv_echo main.cpp echo_info.cpp topic_echo.cpp discovery_list.cpp)
target_link_libraries(auv_echo PRIVATE auv_echo_core auv_dds)

set_property(GLOBAL APPEND PROPERTY AUV_CORE_LIBS auv_echo_core)

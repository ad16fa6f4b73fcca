add_library(auv_guidance_core STATIC guidance_core.cpp guidance_logic.cpp cable_line_estimate.cpp current_estimate.cpp)
target_include_directories(auv_guidance_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(auv_guidance_core PUBLIC auv_common auv_msg_types)

add_executable(auv_guidance main.cpp guidance_info.cpp)
target_link_libraries(auv_guidance PRIVATE auv_guidance_core auv_dds)

set_property(GLOBAL APPEND PROPERTY AUV_CORE_LIBS auv_guidance_core)

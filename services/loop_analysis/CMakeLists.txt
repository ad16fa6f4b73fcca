# auv_loop_analysis_core: the unconstrained MPC as a linear feedback, closed around the vehicle's
# linearisation (poles, damping). No DDS.
add_library(auv_loop_analysis_core STATIC loop_analysis.cpp)
target_include_directories(auv_loop_analysis_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(auv_loop_analysis_core PUBLIC auv_common auv_mpc_core)

add_executable(auv_loop_analysis main.cpp loop_analysis_info.cpp)
target_link_libraries(auv_loop_analysis PRIVATE auv_loop_analysis_core)

set_property(GLOBAL APPEND PROPERTY AUV_CORE_LIBS auv_loop_analysis_core)

add_library(auv_mpc_core STATIC yaw_model.cpp mpc_problem.cpp qp_solver.cpp ga_operators.cpp ga_optimizer.cpp mpc_controller.cpp mpc_logic.cpp)
target_include_directories(auv_mpc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(auv_mpc_core PUBLIC auv_common auv_msg_types)

add_executable(auv_mpc main.cpp mpc_info.cpp)
target_link_libraries(auv_mpc PRIVATE auv_mpc_core auv_dds)

set_property(GLOBAL APPEND PROPERTY AUV_CORE_LIBS auv_mpc_core)

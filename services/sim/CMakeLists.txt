add_executable(auv_sim main.cpp sim_info.cpp flight.cpp sweep.cpp)
target_link_libraries(auv_sim PRIVATE auv_plant_core auv_guidance_core auv_mpc_core auv_recorder_core)

# auv_identify_core: PRBS test signal and least-squares fit of the 2-state yaw model (paper Eq. 19).
# Uses the ZOH discretisation of the MPC core, so the fitted model is the one the MPC predicts with,
# and the plant core for the experiment (the same VehicleSimulator as auv_plant and auv_sim); one
# run of auv_identify (identification) and what it writes (identify_report).
add_library(auv_identify_core STATIC prbs.cpp yaw_identification.cpp experiment.cpp identification.cpp
                                     identify_report.cpp)
target_include_directories(auv_identify_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(auv_identify_core PUBLIC auv_common auv_mpc_core auv_plant_core)

# auv_identify: drives the plant core open loop with the PRBS, fits, writes a model file. No DDS.
add_executable(auv_identify main.cpp identify_info.cpp)
target_link_libraries(auv_identify PRIVATE auv_identify_core)

set_property(GLOBAL APPEND PROPERTY AUV_CORE_LIBS auv_identify_core)

add_library(auv_plant_core STATIC plant_core.cpp plant_logic.cpp vehicle_ticks.cpp nps_auv_dynamics.cpp seabed_cable.cpp)
target_include_directories(auv_plant_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(auv_plant_core PUBLIC auv_common auv_msg_types)

add_executable(auv_plant main.cpp plant_info.cpp)
target_link_libraries(auv_plant PRIVATE auv_plant_core auv_dds)

set_property(GLOBAL APPEND PROPERTY AUV_CORE_LIBS auv_plant_core)

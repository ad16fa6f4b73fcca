# auv_vehicle_emulator: the vehicle at the far end of auv_bridge's link, flown by the plant core.
# Its fault injection for the link tests (attacks at a tick, a flood of junk) is a small pure library.
add_library(auv_emulator_faults STATIC fault_injection.cpp)
target_include_directories(auv_emulator_faults PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(auv_emulator_faults PUBLIC auv_vehicle_protocol)
set_property(GLOBAL APPEND PROPERTY AUV_CORE_LIBS auv_emulator_faults)

add_executable(auv_vehicle_emulator main.cpp vehicle_emulator_info.cpp fault_injector.cpp)
# auv_dds only for RateLimitedLog (node.hpp): the emulator itself joins no DDS domain.
target_link_libraries(auv_vehicle_emulator PRIVATE auv_emulator_faults auv_bridge_core auv_vehicle_link auv_plant_core auv_dds)

# auv_vehicle_emulator: the vehicle at the far end of auv_bridge's link, flown by the plant core.
add_executable(auv_vehicle_emulator main.cpp)
# auv_dds only for RateLimitedLog (node.hpp): the emulator itself joins no DDS domain.
target_link_libraries(auv_vehicle_emulator PRIVATE auv_bridge_core auv_vehicle_link auv_plant_core auv_dds)

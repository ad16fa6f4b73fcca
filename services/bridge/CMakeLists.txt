# auv_bridge: the DDS interface of auv_plant, with a real vehicle at the far end of a line protocol.
# Three libraries, from pure to I/O: the protocol (no I/O), the bridge tick logic (no I/O, no DDS),
# the link (config + UDP/serial transports). Then the thin node.

# The sentence protocol: framing, checksum, tag (HMAC-SHA256, OpenSSL), the handshake and its
# session key, parser, encoder, line assembler, plausibility of a state. No I/O.
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)
add_library(auv_vehicle_protocol STATIC vehicle_protocol.cpp line_assembler.cpp link_auth.cpp link_handshake.cpp
                                        plausibility.cpp)
target_include_directories(auv_vehicle_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(auv_vehicle_protocol PUBLIC OpenSSL::Crypto)

# The link: its config file (strict YAML), the transports behind one interface, and the pump that
# reads the bridge's end on its own thread.
foreach(kind udp serial)
  set(src ${AUV_SOURCE_DIR}/config/bridge/${kind}.yaml)
  set(inc ${CMAKE_CURRENT_BINARY_DIR}/generated/link_${kind}_example.inc)
  add_custom_command(
    OUTPUT ${inc}
    COMMAND ${CMAKE_COMMAND} -DIN=${src} -DOUT=${inc} -P ${AUV_SOURCE_DIR}/common/embed_text.cmake
    DEPENDS ${src} ${AUV_SOURCE_DIR}/common/embed_text.cmake
    COMMENT "Embedding config/bridge/${kind}.yaml for --example")
  list(APPEND link_examples ${inc})
endforeach()
add_library(auv_vehicle_link STATIC link_config.cpp link_transport.cpp link_pump.cpp ${link_examples})
target_include_directories(auv_vehicle_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(auv_vehicle_link PUBLIC auv_vehicle_protocol auv_common)

# The bridge at message level: tick state machine, failsafes, sentence <-> message.
add_library(auv_bridge_core STATIC bridge_logic.cpp)
target_include_directories(auv_bridge_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(auv_bridge_core PUBLIC auv_vehicle_protocol auv_plant_core auv_common auv_msg_types)

add_executable(auv_bridge main.cpp bridge_info.cpp)
target_link_libraries(auv_bridge PRIVATE auv_bridge_core auv_vehicle_link auv_dds)

set_property(GLOBAL APPEND PROPERTY AUV_CORE_LIBS auv_vehicle_protocol auv_vehicle_link auv_bridge_core)

# The libFuzzer target of the parser (tests/fuzz/nmea_fuzz.cpp) needs clang whatever compiler this
# build uses: tests/fuzz/run_nmea_fuzz.sh builds it from the protocol sources and runs it, bounded.

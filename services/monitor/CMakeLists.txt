# auv_monitor: the per-vehicle aggregation and when it is published (no DDS, no HTTP), the page
# (web/, embedded at build time) and the thin node serving it with cpp-httplib (Debian's
# libcpp-httplib-dev: a shared library, found by pkg-config).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_library(auv_monitor_core STATIC fleet_view.cpp monitor_logic.cpp)
target_include_directories(auv_monitor_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(auv_monitor_core PUBLIC auv_common auv_echo_core auv_msg_types)

set(AUV_WEB_FILES ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html ${CMAKE_CURRENT_SOURCE_DIR}/web/app.js
                  ${CMAKE_CURRENT_SOURCE_DIR}/web/style.css)
set(AUV_WEB_INC ${CMAKE_CURRENT_BINARY_DIR}/generated/web_assets.inc)
string(REPLACE ";" "|" AUV_WEB_FILES_ARG "${AUV_WEB_FILES}")
add_custom_command(
  OUTPUT ${AUV_WEB_INC}
  COMMAND ${CMAKE_COMMAND} -DOUT=${AUV_WEB_INC} -DFILES=${AUV_WEB_FILES_ARG}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${AUV_WEB_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the monitor's page (services/monitor/web)"
  VERBATIM)

add_executable(auv_monitor main.cpp monitor_info.cpp monitor_server.cpp ${AUV_WEB_INC})
target_include_directories(auv_monitor PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(auv_monitor PRIVATE auv_monitor_core auv_dds PkgConfig::HTTPLIB Threads::Threads)

set_property(GLOBAL APPEND PROPERTY AUV_CORE_LIBS auv_monitor_core)

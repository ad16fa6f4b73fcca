# auv_params: the mission file's parameter declarations written out as docs/parameters.md, the JSON
# Schema config/mission.schema.json and the annotated example. No DDS.
find_package(nlohmann_json 3 REQUIRED)
add_library(auv_params_core STATIC params_docs.cpp)
target_include_directories(auv_params_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(auv_params_core PUBLIC auv_common nlohmann_json::nlohmann_json)

add_executable(auv_params main.cpp)
target_link_libraries(auv_params PRIVATE auv_params_core)

set_property(GLOBAL APPEND PROPERTY AUV_CORE_LIBS auv_params_core)

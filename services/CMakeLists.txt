# One folder per process. Each builds its core (no DDS) as a library, then the thin node on top.
add_subdirectory(plant)
add_subdirectory(guidance)
add_subdirectory(mpc)
add_subdirectory(recorder)
add_subdirectory(sim)
# Tools and processes added folder by folder (AUV_EXCLUDE_SERVICES: folders a build tree leaves out).
set(AUV_EXCLUDE_SERVICES "" CACHE STRING "service folders to leave out of this build tree")
foreach(dir identify loop_analysis bridge vehicle_emulator echo monitor params replay)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt AND NOT dir IN_LIST AUV_EXCLUDE_SERVICES)
    add_subdirectory(${dir})
  endif()
endforeach()

# Benchmarks (scripts/bench.sh runs them all and writes the table): Google Benchmark of the cores,
# and the floors the system figures are measured against, the DDS ping-pong and the bare clock.
find_package(benchmark REQUIRED)

add_executable(auv_core_bench core_bench.cpp)
target_link_libraries(auv_core_bench PRIVATE auv_mpc_core auv_plant_core auv_guidance_core auv_common
                      benchmark::benchmark)
target_compile_definitions(auv_core_bench PRIVATE AUV_SOURCE_DIR="${AUV_SOURCE_DIR}")

add_executable(auv_bench_pingpong dds_pingpong.cpp)
target_link_libraries(auv_bench_pingpong PRIVATE auv_dds)

add_executable(auv_bench_timer_probe timer_probe.cpp)
target_link_libraries(auv_bench_timer_probe PRIVATE auv_common)

# Benchmarks are programs apart from the tests: no timing is ever asserted in a test.
# sim_bench covers the simulator and the sweep; replay_bench, charts_bench and frames_bench
# are defined beside their libraries (replay/, render/), which they link.
add_executable(sim_bench sim_bench.cpp sweep_bench.cpp)
target_link_libraries(sim_bench PRIVATE loopscope_sim benchmark::benchmark benchmark::benchmark_main
                                        loopscope_options)
target_compile_definitions(sim_bench PRIVATE LOOPSCOPE_ASSET_DIR="${LOOPSCOPE_ASSET_DIR}")

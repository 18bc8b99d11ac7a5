# Benchmarks are programs apart from the tests: no timing is ever asserted in a test.
file(GLOB LOOPSCOPE_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(LOOPSCOPE_BENCH_SOURCES)
  add_executable(sim_bench ${LOOPSCOPE_BENCH_SOURCES})
  target_link_libraries(sim_bench PRIVATE loopscope_sim benchmark::benchmark benchmark::benchmark_main
                                          loopscope_options)
  target_compile_definitions(sim_bench PRIVATE LOOPSCOPE_ASSET_DIR="${LOOPSCOPE_ASSET_DIR}")
endif()

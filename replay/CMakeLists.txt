# Replay: reads traces (sim -> trace -> replay), indexes them over time, answers
# "where is everything at t?", finds routing loops, verifies and clips traces.
# Depends on sim/ only; render/ builds on it.
file(GLOB LOOPSCOPE_REPLAY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(loopscope_replay STATIC ${LOOPSCOPE_REPLAY_SOURCES})
target_link_libraries(loopscope_replay PUBLIC loopscope_sim PRIVATE loopscope_options)

# The replay benchmark is its own program, beside the library it measures.
if(LOOPSCOPE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(replay_bench ${PROJECT_SOURCE_DIR}/bench/replay_bench.cpp)
  target_link_libraries(replay_bench PRIVATE loopscope_replay benchmark::benchmark
                                             benchmark::benchmark_main loopscope_options)
  target_compile_definitions(replay_bench PRIVATE LOOPSCOPE_ASSET_DIR="${LOOPSCOPE_ASSET_DIR}")
endif()

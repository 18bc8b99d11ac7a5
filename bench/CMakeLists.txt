# Every benchmark program: apart from the tests, since no timing is ever asserted in a test.
# `make bench` runs them all; docs/*.md say what each measures.
function(loopscope_add_bench name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LIBS")
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} benchmark::benchmark loopscope_options)
  target_compile_definitions(${name} PRIVATE LOOPSCOPE_ASSET_DIR="${LOOPSCOPE_ASSET_DIR}")
endfunction()

# The simulator, the router and the sweep.
loopscope_add_bench(sim_bench SOURCES sim_bench.cpp sweep_bench.cpp
                    LIBS loopscope_sweep loopscope_sim_io benchmark::benchmark_main)
# Loading and indexing traces, state queries.
loopscope_add_bench(replay_bench SOURCES replay_bench.cpp
                    LIBS loopscope_replay benchmark::benchmark_main)
# One boxplot PNG against matplotlib drawing the same data.
loopscope_add_bench(charts_bench SOURCES charts_bench.cpp LIBS loopscope_charts loopscope_cairo)
# ms a 1920x1080 frame of the default network with 55 vehicles, GL and Cairo, +- PNG.
loopscope_add_bench(frames_bench SOURCES frames_bench.cpp LIBS loopscope_frames Threads::Threads)
# Frames at city scale: a 30,276-node grid with 10,000 vehicles at 1920x1080, GL, stage by stage.
loopscope_add_bench(city_frames_bench SOURCES city_frames_bench.cpp
                    LIBS loopscope_frames loopscope_sim_io)
# Video encoding in-process against PNG frames + the ffmpeg program, in the same run.
loopscope_add_bench(video_bench SOURCES video_bench.cpp LIBS loopscope_frames Threads::Threads)
# The real networks benchmarks may read (../shared/networks beside the project, never needed
# by the product); a benchmark skips, saying why, when they are absent.
set(LOOPSCOPE_SHARED_NETWORKS "${CMAKE_SOURCE_DIR}/../shared/networks" CACHE PATH
    "The shared real networks (TNTP, OSM) for tests and benchmarks")
# The router on Berlin-Center: plain Dijkstra against A* with landmarks.
loopscope_add_bench(router_bench SOURCES router_bench.cpp LIBS loopscope_sim_io)
target_compile_definitions(router_bench PRIVATE LOOPSCOPE_SHARED_NETWORKS="${LOOPSCOPE_SHARED_NETWORKS}")
# City scale (issue 14): load, info, router and first-plan times with peak RSS, on
# Berlin-Center and a generated 102,400-node grid.
loopscope_add_bench(city_bench SOURCES city_bench.cpp LIBS loopscope_sim_io Threads::Threads)
target_compile_definitions(city_bench PRIVATE LOOPSCOPE_SHARED_NETWORKS="${LOOPSCOPE_SHARED_NETWORKS}")

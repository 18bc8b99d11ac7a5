# The paper's experiment: grids of cells, runs on worker threads, checkpoints, shards and
# their merge, the CSV files, Tables I and II and the comparison with the paper.
file(GLOB LOOPSCOPE_SWEEP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(loopscope_sweep STATIC ${LOOPSCOPE_SWEEP_SOURCES})
target_link_libraries(loopscope_sweep PUBLIC loopscope_sim nlohmann_json::nlohmann_json
                                      PRIVATE loopscope_options Threads::Threads)

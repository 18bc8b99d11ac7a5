file(GLOB LOOPSCOPE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(loopscope ${LOOPSCOPE_CLI_SOURCES})
target_link_libraries(loopscope PRIVATE loopscope_sim_io loopscope_sweep loopscope_replay
                                        loopscope_charts loopscope_frames CLI11::CLI11
                                        Threads::Threads loopscope_options)
target_compile_definitions(loopscope PRIVATE LOOPSCOPE_ASSET_DIR="${LOOPSCOPE_ASSET_DIR}")

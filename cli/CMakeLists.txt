# What every subcommand shares: how a failure ends (exit_code.h).
add_library(loopscope_cli_common STATIC exit_code.cpp)
target_link_libraries(loopscope_cli_common PUBLIC loopscope_base PRIVATE loopscope_options)

file(GLOB LOOPSCOPE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM LOOPSCOPE_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/exit_code.cpp)
add_executable(loopscope ${LOOPSCOPE_CLI_SOURCES})
target_link_libraries(loopscope PRIVATE loopscope_cli_common loopscope_sim_io loopscope_sweep
                                        loopscope_replay loopscope_charts loopscope_frames
                                        CLI11::CLI11 Threads::Threads loopscope_options)
target_compile_definitions(loopscope PRIVATE LOOPSCOPE_ASSET_DIR="${LOOPSCOPE_ASSET_DIR}")

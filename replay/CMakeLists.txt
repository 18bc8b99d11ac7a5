# Replay: reads traces (sim -> trace -> replay), indexes them over time, answers
# "where is everything at t?", finds routing loops, verifies and clips traces.
# Depends on sim/ only; render/ builds on it.
file(GLOB LOOPSCOPE_REPLAY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(loopscope_replay STATIC ${LOOPSCOPE_REPLAY_SOURCES})
find_package(ZLIB REQUIRED)  # line_reader: .jsonl.gz traces
target_link_libraries(loopscope_replay PUBLIC loopscope_sim_io PRIVATE loopscope_options ZLIB::ZLIB)

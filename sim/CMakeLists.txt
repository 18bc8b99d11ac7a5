# The simulator, in four libraries (docs/architecture.md):
#   base/   loopscope_base    Status, file writing, input limits, the CSV dialect
#   .       loopscope_sim     the model: network, router, route cache, scenario (and its file),
#                             mechanisms, engine, metrics
#   io/     loopscope_sim_io  network files (GraphML, JSON), the generator, the trace format/writer
#   sweep/  loopscope_sweep   the experiment: grid, runs, checkpoint, merge, tables, comparison
# None of them includes replay/ or render/ (sim -> trace -> replay -> render).
add_subdirectory(base)

file(GLOB LOOPSCOPE_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(loopscope_sim STATIC ${LOOPSCOPE_SIM_SOURCES})
target_link_libraries(loopscope_sim PUBLIC loopscope_base
                                    PRIVATE loopscope_options nlohmann_json::nlohmann_json)

add_subdirectory(io)
add_subdirectory(sweep)

# Networks and traces as files: GraphML and JSON networks, the seeded generator, the trace
# format (shared with replay/) and the trace writer.
file(GLOB LOOPSCOPE_SIM_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(loopscope_sim_io STATIC ${LOOPSCOPE_SIM_IO_SOURCES})
target_link_libraries(loopscope_sim_io PUBLIC loopscope_sim nlohmann_json::nlohmann_json
                                       PRIVATE pugixml::pugixml loopscope_options)

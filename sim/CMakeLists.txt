# The simulator: network, routing, scenarios, engine, metrics, trace writer.
# Depends on nothing else in the project (sim -> trace -> replay -> render).
file(GLOB LOOPSCOPE_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(loopscope_sim STATIC ${LOOPSCOPE_SIM_SOURCES})
target_include_directories(loopscope_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(loopscope_sim PUBLIC nlohmann_json::nlohmann_json PRIVATE pugixml::pugixml
                                    loopscope_options)
target_compile_definitions(loopscope_sim PUBLIC LOOPSCOPE_VERSION="${PROJECT_VERSION}")

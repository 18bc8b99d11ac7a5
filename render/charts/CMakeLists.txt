file(GLOB LOOPSCOPE_CHARTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(loopscope_charts STATIC ${LOOPSCOPE_CHARTS_SOURCES})
target_link_libraries(loopscope_charts PUBLIC loopscope_draw loopscope_sweep
                                       PRIVATE loopscope_options)

file(GLOB LOOPSCOPE_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(loopscope_scene STATIC ${LOOPSCOPE_SCENE_SOURCES})
target_link_libraries(loopscope_scene PUBLIC loopscope_draw loopscope_replay
                                      PRIVATE loopscope_options)

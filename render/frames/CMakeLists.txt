file(GLOB LOOPSCOPE_FRAMES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(loopscope_frames STATIC ${LOOPSCOPE_FRAMES_SOURCES})
target_link_libraries(loopscope_frames PUBLIC loopscope_scene loopscope_cairo loopscope_gl
                                              loopscope_png loopscope_video Threads::Threads
                                       PRIVATE loopscope_options)

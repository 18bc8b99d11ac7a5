# FFmpeg's libraries (never the ffmpeg program).
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
file(GLOB LOOPSCOPE_VIDEO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(loopscope_video STATIC ${LOOPSCOPE_VIDEO_SOURCES})
target_link_libraries(loopscope_video PUBLIC loopscope_draw
                                      PRIVATE loopscope_options PkgConfig::LIBAV)

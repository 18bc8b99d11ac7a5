# OpenGL 3.3 core off screen through Mesa's OSMesa (osmesa_context.h), which is loaded
# with dlopen when a GL context is first made: only its headers are used here, so nothing
# that links this library maps OSMesa or LLVM until it draws with GL.
pkg_check_modules(OSMESA REQUIRED osmesa)
file(GLOB LOOPSCOPE_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(loopscope_gl STATIC ${LOOPSCOPE_GL_SOURCES})
target_include_directories(loopscope_gl PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(loopscope_gl PUBLIC loopscope_draw
                                   PRIVATE loopscope_options ${CMAKE_DL_LIBS})

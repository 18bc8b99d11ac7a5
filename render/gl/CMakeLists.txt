# OpenGL 3.3 core off screen through Mesa's OSMesa (osmesa_context.h).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
file(GLOB LOOPSCOPE_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(loopscope_gl STATIC ${LOOPSCOPE_GL_SOURCES})
target_link_libraries(loopscope_gl PUBLIC loopscope_draw
                                   PRIVATE loopscope_options PkgConfig::OSMESA)

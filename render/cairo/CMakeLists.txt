pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
file(GLOB LOOPSCOPE_CAIRO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(loopscope_cairo STATIC ${LOOPSCOPE_CAIRO_SOURCES})
target_link_libraries(loopscope_cairo PUBLIC loopscope_draw loopscope_png
                                      PRIVATE loopscope_options PkgConfig::CAIRO)

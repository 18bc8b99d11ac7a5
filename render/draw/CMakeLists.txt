pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
file(GLOB LOOPSCOPE_DRAW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(loopscope_draw STATIC ${LOOPSCOPE_DRAW_SOURCES})
target_link_libraries(loopscope_draw PUBLIC loopscope_base
                                     PRIVATE loopscope_options PkgConfig::FREETYPE)

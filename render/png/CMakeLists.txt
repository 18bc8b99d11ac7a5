pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
find_package(ZLIB REQUIRED)  # the PNG writer deflates bands of rows itself (png_io.h)
file(GLOB LOOPSCOPE_PNG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(loopscope_png STATIC ${LOOPSCOPE_PNG_SOURCES})
target_link_libraries(loopscope_png PUBLIC loopscope_draw
                                    PRIVATE loopscope_options PkgConfig::LIBPNG ZLIB::ZLIB
                                            Threads::Threads)

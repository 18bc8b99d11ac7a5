# Figures: charts built as plain draw lists (render/draw_list.h), rasterized by Cairo to PNG,
# SVG and PDF with the bundled fonts. Depends on sim (its CSV reader and statistics).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
# Video: FFmpeg's libraries (never the ffmpeg program).
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
# Frames: OpenGL 3.3 core off screen through Mesa's OSMesa (render/osmesa_context.h).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # the PNG writer deflates bands of rows itself (render/png_io.h)

file(GLOB LOOPSCOPE_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(loopscope_render STATIC ${LOOPSCOPE_RENDER_SOURCES})
target_link_libraries(loopscope_render PUBLIC loopscope_sim loopscope_replay
                                       PRIVATE loopscope_options PkgConfig::CAIRO
                                               PkgConfig::FREETYPE PkgConfig::LIBPNG
                                               PkgConfig::LIBAV PkgConfig::OSMESA
                                               Threads::Threads ZLIB::ZLIB)

# tests/CMakeLists.txt builds render_tests from tests/render/*_test.cpp only. The golden-image
# harness beside those tests is not itself a test, the SVG test parses with pugixml and the
# deflate test inflates with zlib, so these are added to render_tests once it exists: at the
# end of the top-level directory.
function(loopscope_render_test_extras)
  if(TARGET render_tests)
    target_sources(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/render/golden_image.cpp)
    find_package(ZLIB REQUIRED)  # imported targets are per directory: find it here again
    target_link_libraries(render_tests PRIVATE pugixml::pugixml ZLIB::ZLIB)
  endif()
endfunction()
if(LOOPSCOPE_BUILD_TESTS)
  cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL loopscope_render_test_extras)
endif()

# One boxplot PNG against matplotlib drawing the same data (bench/charts_bench.cpp). Built
# here because bench/CMakeLists.txt links only loopscope_sim.
if(LOOPSCOPE_BUILD_BENCHMARKS)
  add_executable(charts_bench ${PROJECT_SOURCE_DIR}/bench/charts_bench.cpp)
  target_link_libraries(charts_bench PRIVATE loopscope_render loopscope_options)
  target_compile_definitions(charts_bench PRIVATE LOOPSCOPE_ASSET_DIR="${LOOPSCOPE_ASSET_DIR}")
endif()

# ms a 1920x1080 frame of the default network with 55 vehicles, GL and Cairo, with and
# without PNG (bench/frames_bench.cpp).
if(LOOPSCOPE_BUILD_BENCHMARKS)
  add_executable(frames_bench ${PROJECT_SOURCE_DIR}/bench/frames_bench.cpp)
  target_link_libraries(frames_bench PRIVATE loopscope_render loopscope_options Threads::Threads)
  target_compile_definitions(frames_bench PRIVATE LOOPSCOPE_ASSET_DIR="${LOOPSCOPE_ASSET_DIR}")
endif()

# Video encoding in-process against PNG frames + the ffmpeg program, in the same run, and
# where the time goes (bench/video_bench.cpp; docs/rendering.md, "Speed").
if(LOOPSCOPE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(video_bench ${PROJECT_SOURCE_DIR}/bench/video_bench.cpp)
  target_link_libraries(video_bench PRIVATE loopscope_render loopscope_options benchmark::benchmark
                                            Threads::Threads)
  target_compile_definitions(video_bench PRIVATE LOOPSCOPE_ASSET_DIR="${LOOPSCOPE_ASSET_DIR}")
endif()

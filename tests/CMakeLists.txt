# One GoogleTest binary per library, its sources mirroring the library's folder
# (tests/sim/io/ tests sim/io/). Tests find fixtures through LOOPSCOPE_TEST_DATA.
include(GoogleTest)

# The real networks tests may read (../shared/networks beside the project); a test skips,
# saying why, when they are absent. The product never needs them.
set(LOOPSCOPE_SHARED_NETWORKS "${CMAKE_SOURCE_DIR}/../shared/networks" CACHE PATH
    "The shared real networks (TNTP, OSM) for tests and benchmarks")

# Where tests find fixtures, assets and a place for their failure artifacts.
add_library(loopscope_test_paths INTERFACE)
target_compile_definitions(loopscope_test_paths INTERFACE
  LOOPSCOPE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LOOPSCOPE_ASSET_DIR="${LOOPSCOPE_ASSET_DIR}"
  LOOPSCOPE_TEST_BUILD_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  LOOPSCOPE_SHARED_NETWORKS="${LOOPSCOPE_SHARED_NETWORKS}")

# loopscope_add_tests(NAME DIR LIBS...): NAME from every DIR/*_test.cpp, linked to LIBS.
function(loopscope_add_tests name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main loopscope_options
                                        loopscope_test_paths)
  # Mesa's shader cache off: tests write nothing to ~/.cache, and no cache-writer thread is
  # still running when a sanitizer build's leak check stops the process at exit. (The
  # tracer crash once blamed on that thread is the runtime's, tools/sanitizer_defaults.cpp.)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
endfunction()

find_package(ZLIB REQUIRED)  # gzip files read back and made by hand in the tests
loopscope_add_tests(base_tests sim/base loopscope_base ZLIB::ZLIB)
loopscope_add_tests(sim_tests sim loopscope_sim loopscope_sim_io)  # fixtures from the generator
loopscope_add_tests(sim_io_tests sim/io loopscope_sim_io)
loopscope_add_tests(sweep_tests sim/sweep loopscope_sweep loopscope_sim_io)
loopscope_add_tests(replay_tests replay loopscope_replay)

# The golden-image harness and the shared render fixtures (tests/render/*.h) serve every
# render test binary.
add_library(render_test_support STATIC render/golden_image.cpp)
target_link_libraries(render_test_support PUBLIC loopscope_png GTest::gtest
                                          PRIVATE loopscope_options loopscope_test_paths)
loopscope_add_tests(draw_tests render/draw loopscope_draw loopscope_charts loopscope_cairo
                    render_test_support)
loopscope_add_tests(png_tests render/png loopscope_png loopscope_charts loopscope_cairo
                    render_test_support ZLIB::ZLIB)  # draws a chart to encode
loopscope_add_tests(charts_tests render/charts loopscope_charts loopscope_cairo
                    render_test_support)
loopscope_add_tests(cairo_tests render/cairo loopscope_cairo loopscope_charts render_test_support
                    pugixml::pugixml)
loopscope_add_tests(scene_tests render/scene loopscope_scene loopscope_cairo loopscope_sim_io
                    render_test_support)
loopscope_add_tests(gl_tests render/gl loopscope_gl loopscope_frames render_test_support)
loopscope_add_tests(video_tests render/video loopscope_video render_test_support)
loopscope_add_tests(frames_tests render/frames loopscope_frames render_test_support)

# The command line, tested as a user runs it (exit codes, messages, files); it decodes the
# videos `render` writes (render/video/video_decoder.h).
loopscope_add_tests(cli_tests cli loopscope_cli_common loopscope_sim_io loopscope_sweep
                    loopscope_video loopscope_png)
target_compile_definitions(cli_tests PRIVATE LOOPSCOPE_BIN="$<TARGET_FILE:loopscope>"
                                            LOOPSCOPE_TEST_SOURCE="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_tests loopscope)

# The sanitizer build's own check: a program that leaks must be reported, with the default
# options every executable of that build gets (tools/sanitizer_defaults.cpp).
if(LOOPSCOPE_SANITIZE)
  add_executable(leak_probe sanitize/leak_probe.cpp)
  target_link_libraries(leak_probe PRIVATE loopscope_options)
  add_test(NAME sanitize.LeakCheckReportsALeak COMMAND leak_probe)
  set_tests_properties(sanitize.LeakCheckReportsALeak PROPERTIES
    PASS_REGULAR_EXPRESSION "Direct leak of 4242 byte\\(s\\)[^\n]*\n[^\n]*malloc[^\n]*\n[^\n]*allocate_and_forget_probe_block")
endif()

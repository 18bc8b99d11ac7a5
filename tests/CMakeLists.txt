# One GoogleTest binary per library. Tests find fixtures through LOOPSCOPE_TEST_DATA.
file(GLOB LOOPSCOPE_SIM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*_test.cpp)
add_executable(sim_tests ${LOOPSCOPE_SIM_TESTS})
target_link_libraries(sim_tests PRIVATE loopscope_sim GTest::gtest GTest::gtest_main
                                        loopscope_options)
target_compile_definitions(sim_tests PRIVATE
  LOOPSCOPE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LOOPSCOPE_ASSET_DIR="${LOOPSCOPE_ASSET_DIR}")
include(GoogleTest)
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60)

# One more test binary per library folder that has tests (replay/, render/, ...).
foreach(lib replay render)
  file(GLOB lib_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/*_test.cpp)
  if(lib_tests AND TARGET loopscope_${lib})
    add_executable(${lib}_tests ${lib_tests})
    target_link_libraries(${lib}_tests PRIVATE loopscope_${lib} GTest::gtest GTest::gtest_main
                                               loopscope_options)
    target_compile_definitions(${lib}_tests PRIVATE
      LOOPSCOPE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
      LOOPSCOPE_ASSET_DIR="${LOOPSCOPE_ASSET_DIR}"
      LOOPSCOPE_TEST_BUILD_DIR="${CMAKE_CURRENT_BINARY_DIR}")
    gtest_discover_tests(${lib}_tests DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

# The command line, tested as a user runs it (exit codes, messages, files).
file(GLOB LOOPSCOPE_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
if(LOOPSCOPE_CLI_TESTS)
  add_executable(cli_tests ${LOOPSCOPE_CLI_TESTS})
  target_link_libraries(cli_tests PRIVATE loopscope_sim GTest::gtest GTest::gtest_main
                                          loopscope_options)
  target_compile_definitions(cli_tests PRIVATE
    LOOPSCOPE_BIN="$<TARGET_FILE:loopscope>"
    LOOPSCOPE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    LOOPSCOPE_ASSET_DIR="${LOOPSCOPE_ASSET_DIR}")
  add_dependencies(cli_tests loopscope)
  if(TARGET loopscope_render)  # decodes the videos `render` writes (render/video_decoder.h)
    target_link_libraries(cli_tests PRIVATE loopscope_render)
  endif()
  gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)
endif()

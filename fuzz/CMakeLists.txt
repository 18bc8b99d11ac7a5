# libFuzzer targets for the parsers of untrusted input. Needs clang:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DLOOPSCOPE_FUZZ=ON -DLOOPSCOPE_SANITIZE=ON
#   cmake --build build-fuzz --target fuzzers
#   scripts/fuzz.sh build-fuzz 10      # every target for 10 minutes (docs/fuzzing.md)
# Each target is also built as a plain program that replays its corpus and regression
# inputs, so tests/fuzz_regressions/ runs in every build (fuzz_regression_test).
set(LOOPSCOPE_FUZZ_TARGETS graphml_fuzzer network_json_fuzzer trace_fuzzer)

add_custom_target(fuzzers)
if(LOOPSCOPE_FUZZ)
  # libFuzzer steers by the coverage of the code under test: without this only the small
  # *_fuzzer.cpp files were instrumented (graphml_fuzzer saw 47 edges). The callbacks the
  # instrumentation calls come from the sanitizer runtime, so the other executables of the
  # build (loopscope, the tests) still link when LOOPSCOPE_SANITIZE is on, as in scripts/fuzz.sh.
  if(NOT LOOPSCOPE_SANITIZE)
    message(WARNING "LOOPSCOPE_FUZZ without LOOPSCOPE_SANITIZE: the libraries are not "
                    "coverage-instrumented, so the fuzzers run blind")
  else()
    foreach(lib loopscope_base loopscope_sim loopscope_sim_io loopscope_replay)
      target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
    endforeach()
  endif()
endif()
foreach(target ${LOOPSCOPE_FUZZ_TARGETS})
  set(libs loopscope_sim_io)
  if(target STREQUAL "trace_fuzzer")
    set(libs loopscope_replay)
  endif()
  if(LOOPSCOPE_FUZZ)
    add_executable(${target} ${target}.cpp)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${target} PRIVATE ${libs} loopscope_options)
    add_dependencies(fuzzers ${target})
  endif()
  # The replay driver: feeds files given on the command line to the same entry point.
  add_executable(${target}_replay ${target}.cpp replay_main.cpp)
  target_link_libraries(${target}_replay PRIVATE ${libs} loopscope_options)
endforeach()
set(LOOPSCOPE_FUZZ_TARGETS ${LOOPSCOPE_FUZZ_TARGETS} PARENT_SCOPE)

# Every build replays the seed corpora and the kept crash inputs through each target.
if(LOOPSCOPE_BUILD_TESTS)
  set(corpus_graphml_fuzzer ${PROJECT_SOURCE_DIR}/tests/data/networks ${PROJECT_SOURCE_DIR}/assets/networks)
  set(corpus_network_json_fuzzer ${PROJECT_SOURCE_DIR}/tests/data/networks)
  set(corpus_trace_fuzzer ${PROJECT_SOURCE_DIR}/tests/data/traces)
  foreach(target ${LOOPSCOPE_FUZZ_TARGETS})
    set(dirs ${corpus_${target}})
    if(EXISTS ${PROJECT_SOURCE_DIR}/tests/fuzz_regressions/${target})
      list(APPEND dirs ${PROJECT_SOURCE_DIR}/tests/fuzz_regressions/${target})
    endif()
    add_test(NAME fuzz_regression.${target} COMMAND ${target}_replay ${dirs})
  endforeach()
endif()

cmake_minimum_required(VERSION 3.20)
project(loopscope VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LOOPSCOPE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LOOPSCOPE_WERROR "Treat warnings as errors" OFF)
option(LOOPSCOPE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LOOPSCOPE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(LOOPSCOPE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

# The drawing commands are a module the binary loads (cli/render_module.h) that holds the
# static libraries too: so they are position-independent, and their symbols hidden so the
# module's copies stay its own (and calls within a library stay direct).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

# Warnings on for our own targets only; -ffp-contract=off so fused multiply-adds
# cannot change results between builds (the determinism contract, docs/model.md).
add_library(loopscope_options INTERFACE)
target_compile_options(loopscope_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                   -Wconversion -Wno-sign-conversion
                                                   -ffp-contract=off)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12's -Wrestrict misfires inside libstdc++'s string concatenation at -O2/-O3.
  target_compile_options(loopscope_options INTERFACE -Wno-restrict)
endif()
if(LOOPSCOPE_WERROR)
  target_compile_options(loopscope_options INTERFACE -Werror)
endif()
if(LOOPSCOPE_SANITIZE)
  target_compile_options(loopscope_options INTERFACE -fsanitize=address,undefined
                                                     -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(loopscope_options INTERFACE -fsanitize=address,undefined)
  # The sanitizers' default options and our leak suppressions, in every executable.
  target_sources(loopscope_options INTERFACE
    $<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:${CMAKE_CURRENT_SOURCE_DIR}/tools/sanitizer_defaults.cpp>)
endif()

find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(pugixml REQUIRED)
find_package(Threads REQUIRED)

# Where the shipped assets live, for tests and benchmarks only: the binary finds them
# relative to itself (cli/assets.h), installed in P/share/loopscope/.
set(LOOPSCOPE_ASSET_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")
install(DIRECTORY assets/ DESTINATION share/loopscope)

# The layers, each only using the ones before it (docs/architecture.md).
add_subdirectory(sim)
add_subdirectory(replay)
add_subdirectory(render)
add_subdirectory(cli)

if(LOOPSCOPE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)
if(LOOPSCOPE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# `cpack` in the build folder: a .deb of what the rules above install (cmake/packaging.cmake).
include(cmake/packaging.cmake)

# Networks and traces as files: GraphML, JSON and TNTP networks, OSM import, projection, the
# seeded generator, the trace format (shared with replay/) and the trace writer.
find_package(PkgConfig REQUIRED)
# PROJ: its header at build time; the library itself is opened with dlopen when a network
# needs projecting (sim/io/projection.h), by the soname found here.
pkg_check_modules(PROJ REQUIRED proj)
find_library(LOOPSCOPE_PROJ_LIBRARY NAMES proj HINTS ${PROJ_LIBRARY_DIRS} REQUIRED)
get_filename_component(proj_real "${LOOPSCOPE_PROJ_LIBRARY}" REALPATH)
get_filename_component(proj_real_name "${proj_real}" NAME)
string(REGEX MATCH "^libproj\\.so\\.[0-9]+" LOOPSCOPE_PROJ_SONAME "${proj_real_name}")
if(NOT LOOPSCOPE_PROJ_SONAME)
  set(LOOPSCOPE_PROJ_SONAME "libproj.so")
endif()
find_package(ZLIB REQUIRED)
# libosmium (header-only) reads OSM files for `network import`: XML (expat), bzip2, PBF (zlib,
# threads).
find_path(LOOPSCOPE_OSMIUM_INCLUDE_DIR osmium/osm.hpp REQUIRED)
find_package(EXPAT REQUIRED)
find_package(BZip2 REQUIRED)
find_package(Threads REQUIRED)

file(GLOB LOOPSCOPE_SIM_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(loopscope_sim_io STATIC ${LOOPSCOPE_SIM_IO_SOURCES})
target_include_directories(loopscope_sim_io PRIVATE ${PROJ_INCLUDE_DIRS} ${LOOPSCOPE_OSMIUM_INCLUDE_DIR})
target_compile_definitions(loopscope_sim_io PRIVATE LOOPSCOPE_PROJ_SONAME="${LOOPSCOPE_PROJ_SONAME}")
target_link_libraries(loopscope_sim_io PUBLIC loopscope_sim nlohmann_json::nlohmann_json
                                       PRIVATE pugixml::pugixml ZLIB::ZLIB EXPAT::EXPAT BZip2::BZip2
                                               Threads::Threads ${CMAKE_DL_LIBS}
                                               loopscope_options)

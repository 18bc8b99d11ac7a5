# The .deb: `cpack -G DEB` in the build folder packs what `cmake --install` puts in a prefix,
# under /usr (loopscope_<version>_<arch>.deb; README.md "Use the .deb").
#
# Depends is computed: dpkg-shlibdeps (dpkg-dev) reads the binary and the drawing module and
# names the Debian packages of the libraries they link (pugixml; Cairo, FreeType, libpng and
# FFmpeg's libraries for the module). OSMesa is opened with dlopen when a GL context is first
# made (render/gl/osmesa_context.h), which dpkg-shlibdeps cannot see; `render` and the paper's
# videos draw with it by default (--backend gl), so libosmesa6 is named by hand, and so is
# PROJ's package (below).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME loopscope)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "loopscope maintainers <maintainers@loopscope.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "routing loops in multi-agent vehicle rerouting: simulator, traces, the paper's experiment")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "loopscope simulates vehicles that reroute around obstacles with and without Object Memory\n\
Management, writes event traces, runs the paper's 216-run experiment with its tables and\n\
draws its figures and videos: loopscope paper --out DIR.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# PROJ is opened the same way when a network needs projecting (sim/io/projection.h): its
# package is the one that owns the library the build found.
set(loopscope_dlopened_depends libosmesa6)
get_filename_component(loopscope_proj_file "${LOOPSCOPE_PROJ_LIBRARY}" REALPATH)
execute_process(COMMAND dpkg -S "${loopscope_proj_file}" OUTPUT_VARIABLE loopscope_proj_owner
                ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
string(REGEX MATCH "^[^:]+" loopscope_proj_package "${loopscope_proj_owner}")
if(loopscope_proj_package)
  list(APPEND loopscope_dlopened_depends ${loopscope_proj_package})
endif()
string(REPLACE ";" ", " CPACK_DEBIAN_PACKAGE_DEPENDS "${loopscope_dlopened_depends}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
include(CPack)

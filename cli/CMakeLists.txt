# The loopscope binary runs every command that draws nothing; the drawing commands (plot,
# render) are a module it loads only when one is given (cli/render_module.h), so the binary
# links none of the render libraries nor Cairo, FreeType, libpng, FFmpeg or OSMesa.

# What both halves use: the assets, the scenario and seed options (run, render loop), how a
# failure ends (exit_code.h).
add_library(loopscope_cli_common STATIC assets.cpp command_line.cpp executable_path.cpp exit_code.cpp
                                        network_load_flags.cpp
                                        scenario_options.cpp seed_option.cpp)
target_link_libraries(loopscope_cli_common PUBLIC loopscope_sim_io CLI11::CLI11
                                           PRIVATE loopscope_options)

add_executable(loopscope main.cpp render_module_loader.cpp child_process.cpp merge_command.cpp
                         network_command.cpp paper_command.cpp replay_command.cpp run_command.cpp
                         study_command.cpp sweep_command.cpp report_command.cpp report_page.cpp)
target_link_libraries(loopscope PRIVATE loopscope_cli_common loopscope_sim_io loopscope_sweep
                                        loopscope_replay CLI11::CLI11 Threads::Threads
                                        ${CMAKE_DL_LIBS} loopscope_options)

# loopscope-render.so, beside the binary (the loader looks there, and in ../lib/loopscope/
# of an installed prefix). The render libraries go in statically; only the entry point is
# exported (render_module.map).
add_library(loopscope-render MODULE render_module_main.cpp plot_command.cpp render_command.cpp
                                    render_loop_command.cpp frame_job.cpp
                                    render_check_command.cpp)
set_target_properties(loopscope-render PROPERTIES PREFIX "" SUFFIX ".so"
                                                  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(loopscope-render PRIVATE loopscope_cli_common loopscope_charts
                                               loopscope_frames loopscope_replay CLI11::CLI11
                                               Threads::Threads loopscope_options)
target_link_options(loopscope-render PRIVATE
                    -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/render_module.map)
set_property(TARGET loopscope-render APPEND PROPERTY LINK_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/render_module.map)
# Building the binary builds the module it loads.
add_dependencies(loopscope loopscope-render)

# The binary finds its assets in share/loopscope/ of the folder above its own (cli/assets.h),
# never through a path compiled in: in the build tree that is a link to the source's assets/.
get_filename_component(loopscope_build_prefix ${CMAKE_CURRENT_BINARY_DIR} DIRECTORY)
file(MAKE_DIRECTORY ${loopscope_build_prefix}/share)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/assets ${loopscope_build_prefix}/share/loopscope SYMBOLIC)

# An installed prefix P: P/bin/loopscope, P/lib/loopscope/loopscope-render.so (where the loader
# looks: cli/render_module_loader.h), P/share/loopscope/ (the assets, top-level CMakeLists.txt),
# P/share/man/man1/loopscope.1. Fixed relative paths, not GNUInstallDirs': the binary finds
# each of them relative to itself.
install(TARGETS loopscope RUNTIME DESTINATION bin)
install(TARGETS loopscope-render LIBRARY DESTINATION lib/loopscope)

# The man page, from --help and --version (help2man) and loopscope.h2m's sections.
find_program(LOOPSCOPE_HELP2MAN help2man)
if(LOOPSCOPE_HELP2MAN)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/loopscope.1
    COMMAND ${LOOPSCOPE_HELP2MAN} --no-info --section=1
            "--name=routing loops in multi-agent vehicle rerouting"
            --include=${CMAKE_CURRENT_SOURCE_DIR}/loopscope.h2m
            --output=${CMAKE_CURRENT_BINARY_DIR}/loopscope.1 $<TARGET_FILE:loopscope>
    DEPENDS loopscope ${CMAKE_CURRENT_SOURCE_DIR}/loopscope.h2m
    COMMENT "Generating the man page loopscope.1 from loopscope --help")
  add_custom_target(loopscope-man ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/loopscope.1)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/loopscope.1 DESTINATION share/man/man1)
else()
  message(WARNING "help2man not found: no man page (scripts/install-deps.sh installs it)")
endif()

# Drawing, one library per subfolder and per third-party stack (docs/architecture.md):
#   draw/    loopscope_draw     the API-neutral draw list, images, palette, fonts (FreeType)
#   png/     loopscope_png      PNG files (libpng, zlib)
#   charts/  loopscope_charts   boxplots and line charts as draw lists, from the sweep's files
#   cairo/   loopscope_cairo    draw lists to PNG, SVG and PDF (Cairo)
#   scene/   loopscope_scene    a moment of a trace as shapes: camera, HUD, the paper's figures
#   gl/      loopscope_gl       draw lists to pixels with OpenGL 3.3 core (OSMesa)
#   video/   loopscope_video    yuv420p, H.264 MP4 encoding and decoding (FFmpeg's libraries)
#   frames/  loopscope_frames   frames of a trace over time: pipeline, PNG/MP4 sequences, side by side
# `plot` needs only draw, png, charts and cairo. The drawing module (cli/render_module.h)
# links them all; nothing links OSMesa, which loopscope_gl loads for a GL context only.
find_package(PkgConfig REQUIRED)
foreach(dir draw png charts cairo scene gl video frames)
  add_subdirectory(${dir})
endforeach()

#pragma once
// The drawing commands (`plot`, `render frames|video|figure|loop`) live in a module,
// loopscope-render.so, that the loopscope binary loads only when one of them is given
// (cli/render_module_loader.h). The module holds the render libraries (statically, its
// symbols hidden) and links Cairo, FreeType, libpng and FFmpeg's libraries; OSMesa it
// loads itself, when a GL context is first made (render/gl/osmesa_context.h). So every
// other command starts without mapping any of them. docs/rendering.md ("The drawing
// module") has the details.
//
// This header is the whole interface between the binary and the module.

namespace loopscope {

// The module's file name, and its one exported function.
inline constexpr const char* kRenderModuleFile = "loopscope-render.so";
inline constexpr const char* kRenderModuleEntry = "loopscope_render_main";

// Runs the drawing command argv names (argv[1] is one of kDrawCommands' names): parses
// the whole argv as the binary does (cli/command_line.h) and returns the exit status.
using RenderModuleEntry = int (*)(int argc, char** argv);

// The drawing commands, as `loopscope --help` lists them without loading the module.
struct DrawingCommand {
  const char* name;
  const char* description;
};
inline constexpr DrawingCommand kPlotCommand = {
    "plot", "Draw the paper's figures from a sweep's CSV files"};
inline constexpr DrawingCommand kRenderCommand = {"render",
                                                  "Draw frames, videos and the paper's figures"};
inline constexpr DrawingCommand kDrawCommands[] = {kPlotCommand, kRenderCommand};

}  // namespace loopscope

extern "C" int loopscope_render_main(int argc, char** argv);

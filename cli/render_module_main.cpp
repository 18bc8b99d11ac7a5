// The drawing module's entry point (cli/render_module.h): the `plot` and `render`
// subcommands, parsed and run as loopscope would.

#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/command_line.h"
#include "cli/plot_command.h"
#include "cli/render_check_command.h"
#include "cli/render_command.h"
#include "cli/render_loop_command.h"
#include "cli/render_module.h"

namespace loopscope {
namespace {

int run_draw_command(int argc, char** argv) {
  CLI::App app;
  describe_loopscope_app(&app);
  PlotCommandOptions plot_options;
  const PlotCommand plot = add_plot_command(app, &plot_options);
  RenderFramesOptions frames_options;
  RenderFigureOptions figure_options;
  RenderVideoOptions video_options;
  const RenderCommand render =
      add_render_command(app, &frames_options, &figure_options, &video_options);
  RenderLoopOptions loop_options;
  CLI::App* loop = add_render_loop_command(app.get_subcommand(kRenderCommand.name), &loop_options);
  RenderCheckOptions check_options;
  CLI::App* check =
      add_render_check_command(app.get_subcommand(kRenderCommand.name), &check_options);

  if (const int code = parse_loopscope_args(app, argc, argv); code >= 0) return code;
  if (plot.boxplot->parsed()) return plot_boxplot_command(plot_options);
  if (plot.lines->parsed()) return plot_lines_command(plot_options);
  if (render.frames->parsed()) return render_frames_command(frames_options);
  if (render.figure->parsed()) return render_figure_command(figure_options);
  if (render.video->parsed()) return render_video_command(video_options);
  if (loop->parsed()) return render_loop_command(loop_options);
  if (check->parsed()) return render_check_command(check_options);
  return 2;
}

}  // namespace
}  // namespace loopscope

extern "C" __attribute__((visibility("default"))) int loopscope_render_main(int argc, char** argv) {
  // Nothing may unwind into the binary through a C function.
  try {
    return loopscope::run_draw_command(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "loopscope: " << e.what() << "\n";
    return 1;
  }
}

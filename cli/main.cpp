// loopscope: one binary, one subcommand per job. Each subcommand lives in its own
// cli/<name>_command.{h,cpp}; this file only wires them to CLI11.

#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/merge_command.h"
#include "cli/network_command.h"
#include "cli/plot_command.h"
#include "cli/render_command.h"
#include "cli/render_loop_command.h"
#include "cli/replay_command.h"
#include "cli/run_command.h"
#include "cli/sweep_command.h"

int main(int argc, char** argv) {
  CLI::App app{"loopscope: routing loops in multi-agent vehicle rerouting"};
  app.set_version_flag("--version", std::string("loopscope ") + LOOPSCOPE_VERSION);
  app.require_subcommand(1);

  loopscope::RunCommandOptions run_options;
  CLI::App* run = loopscope::add_run_command(app, &run_options);
  loopscope::ReplayCommandOptions replay_options;
  CLI::App* replay = loopscope::add_replay_command(app, &replay_options);
  loopscope::SweepCommandOptions sweep_options;
  CLI::App* sweep = loopscope::add_sweep_command(app, &sweep_options);
  loopscope::MergeCommandOptions merge_options;
  CLI::App* merge = loopscope::add_merge_command(app, &merge_options);
  loopscope::PlotCommandOptions plot_options;
  const loopscope::PlotCommand plot = loopscope::add_plot_command(app, &plot_options);
  loopscope::RenderFramesOptions render_frames_options;
  loopscope::RenderFigureOptions render_figure_options;
  loopscope::RenderVideoOptions render_video_options;
  const loopscope::RenderCommand render = loopscope::add_render_command(
      app, &render_frames_options, &render_figure_options, &render_video_options);
  loopscope::RenderLoopOptions render_loop_options;
  CLI::App* render_loop =
      loopscope::add_render_loop_command(app.get_subcommand("render"), &render_loop_options);
  loopscope::NetworkCommandOptions network_options;
  const loopscope::NetworkCommand network = loopscope::add_network_command(app, &network_options);

  // CLI11 reports an unknown first word only as "A subcommand is required"; name it.
  std::string known;
  bool is_known = false;
  for (CLI::App* sub : app.get_subcommands({})) {
    known += " " + sub->get_name();
    if (argc > 1 && sub->check_name(argv[1])) is_known = true;
  }
  if (argc > 1 && argv[1][0] != '-' && !is_known) {
    std::cerr << "loopscope: unknown subcommand '" << argv[1] << "' (one of:" << known
              << "); see loopscope --help\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the usage message
    return 2;     // every usage error exits 2
  }
  if (run->parsed()) return loopscope::run_command(run_options);
  if (replay->parsed()) return loopscope::replay_command(replay_options);
  if (sweep->parsed()) return loopscope::sweep_command(sweep_options);
  if (merge->parsed()) return loopscope::merge_command(merge_options);
  if (plot.boxplot->parsed()) return loopscope::plot_boxplot_command(plot_options);
  if (plot.lines->parsed()) return loopscope::plot_lines_command(plot_options);
  if (render.frames->parsed()) return loopscope::render_frames_command(render_frames_options);
  if (render.figure->parsed()) return loopscope::render_figure_command(render_figure_options);
  if (render.video && render.video->parsed())
    return loopscope::render_video_command(render_video_options);
  if (render_loop->parsed()) return loopscope::render_loop_command(render_loop_options);
  if (network.generate->parsed()) return loopscope::network_generate_command(network_options);
  if (network.info->parsed()) return loopscope::network_info_command(network_options);
  return 2;
}

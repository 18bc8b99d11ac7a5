// loopscope: one binary, one subcommand per job. Each subcommand lives in its own
// cli/<name>_command.{h,cpp}; this file only wires them to CLI11. The drawing commands
// (plot, render) run in the drawing module, loaded only for them (cli/render_module.h):
// the binary itself links nothing that draws.

#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/command_line.h"
#include "cli/merge_command.h"
#include "cli/network_command.h"
#include "cli/paper_command.h"
#include "cli/render_module.h"
#include "cli/render_module_loader.h"
#include "cli/replay_command.h"
#include "cli/run_command.h"
#include "cli/sweep_command.h"

int main(int argc, char** argv) {
  if (argc > 1 && loopscope::is_draw_command(argv[1])) {
    return loopscope::run_render_module(argc, argv);
  }
  CLI::App app;
  loopscope::describe_loopscope_app(&app);

  loopscope::RunCommandOptions run_options;
  CLI::App* run = loopscope::add_run_command(app, &run_options);
  loopscope::ReplayCommandOptions replay_options;
  CLI::App* replay = loopscope::add_replay_command(app, &replay_options);
  loopscope::SweepCommandOptions sweep_options;
  CLI::App* sweep = loopscope::add_sweep_command(app, &sweep_options);
  loopscope::MergeCommandOptions merge_options;
  CLI::App* merge = loopscope::add_merge_command(app, &merge_options);
  loopscope::PaperCommandOptions paper_options;
  CLI::App* paper = loopscope::add_paper_command(app, &paper_options);
  // Listed here for --help; given, they went to the module above.
  for (const loopscope::DrawingCommand& c : loopscope::kDrawCommands) {
    app.add_subcommand(c.name, c.description)->allow_extras();
  }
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
  if (const int code = loopscope::parse_loopscope_args(app, argc, argv); code >= 0) return code;
  if (run->parsed()) return loopscope::run_command(run_options);
  if (replay->parsed()) return loopscope::replay_command(replay_options);
  if (sweep->parsed()) return loopscope::sweep_command(sweep_options);
  if (merge->parsed()) return loopscope::merge_command(merge_options);
  if (paper->parsed()) return loopscope::paper_command(paper_options);
  if (network.generate->parsed()) return loopscope::network_generate_command(network_options);
  if (network.info->parsed()) return loopscope::network_info_command(network_options);
  return 2;
}

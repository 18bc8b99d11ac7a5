// loopscope: one binary, one subcommand per job. Each subcommand lives in its own
// cli/<name>_command.{h,cpp}; this file only wires them to CLI11. The drawing commands
// (plot, render) run in the drawing module, loaded only for them (cli/render_module.h):
// the binary itself links nothing that draws.

#include <CLI/CLI.hpp>

#include "cli/command_line.h"
#include "cli/merge_command.h"
#include "cli/network_command.h"
#include "cli/paper_command.h"
#include "cli/render_module.h"
#include "cli/render_module_loader.h"
#include "cli/replay_command.h"
#include "cli/report_command.h"
#include "cli/run_command.h"
#include "cli/study_command.h"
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
  loopscope::StudyCommandOptions study_options;
  CLI::App* study = loopscope::add_study_command(app, &study_options);
  loopscope::ReportCommandOptions report_options;
  CLI::App* report = loopscope::add_report_command(app, &report_options);
  loopscope::PaperCommandOptions paper_options;
  CLI::App* paper = loopscope::add_paper_command(app, &paper_options);
  // Listed here for --help; given, they went to the module above.
  for (const loopscope::DrawingCommand& c : loopscope::kDrawCommands) {
    app.add_subcommand(c.name, c.description)->allow_extras();
  }
  loopscope::NetworkCommandOptions network_options;
  const loopscope::NetworkCommand network = loopscope::add_network_command(app, &network_options);

  if (const int code = loopscope::parse_loopscope_args(app, argc, argv); code >= 0) return code;
  if (run->parsed()) return loopscope::run_command(run_options);
  if (replay->parsed()) return loopscope::replay_command(replay_options);
  if (sweep->parsed()) return loopscope::sweep_command(sweep_options);
  if (merge->parsed()) return loopscope::merge_command(merge_options);
  if (study->parsed()) return loopscope::study_command(study_options);
  if (report->parsed()) return loopscope::report_command(report_options);
  if (paper->parsed()) return loopscope::paper_command(paper_options);
  if (network.generate->parsed()) return loopscope::network_generate_command(network_options);
  if (network.info->parsed()) return loopscope::network_info_command(network_options);
  if (network.import->parsed()) return loopscope::network_import_command(network_options);
  return 2;
}

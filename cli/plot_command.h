#pragma once
// `loopscope plot boxplot|lines`: the paper's figures from a sweep's output directory
// (docs/charts.md), and `plot lines --study DIR` a study's charts (docs/studies.md). The
// format follows the output name: .png, .svg or .pdf. Runs in the drawing module
// (cli/render_module.h).

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace loopscope {

struct PlotCommandOptions {
  std::string runs = "outputs/sweep";  // the sweep's output directory
  std::string study;                   // lines: a study's output directory instead
  std::string output;                  // -o: .png, .svg or .pdf
  std::string metric = "travel";
  std::string vehicles;  // boxplot: one count (default 55); lines: a list (default all)
  int obstacles = 20;
  std::string pattern = "left-right";
  int trial = -1;                    // boxplot: -1 pools every trial
  std::string configs;               // "all" or a list of 1..6
  bool paper_order = false;          // configurations as the paper orders them: 1, 2, 3, 5, 4, 6
  std::optional<std::string> title;  // replaces the generated title ("" removes it)
  bool no_mean = false;              // boxplot
  bool no_counts = false;            // boxplot
  bool no_bands = false;             // lines: the same as ci = "none"
  std::string ci = "auto";           // lines: auto, bands, bars or none
  double width_in = 8.0;
  double height_in = 5.0;
  double dpi = 200.0;
  int width_px = 0;  // > 0: the PNG's width in pixels instead of --dpi
};

struct PlotCommand {
  CLI::App* boxplot = nullptr;
  CLI::App* lines = nullptr;
};

// Registers the subcommands; `options` must outlive the parse.
PlotCommand add_plot_command(CLI::App& app, PlotCommandOptions* options);
// 0 on success, 1 on a runtime error (unreadable or malformed CSV, an empty selection, an
// unwritable output), 2 on a usage error.
int plot_boxplot_command(const PlotCommandOptions& options);
int plot_lines_command(const PlotCommandOptions& options);

}  // namespace loopscope

#pragma once
// `loopscope paper`: the paper's job, every result into one folder (README.md lists the
// files): the six configurations on the default scenario with their comparison and traces,
// the paper's sweep with its tables and the comparison with the paper (docs/sweep.md), its
// Figures 5-8 (docs/charts.md) and 2 and 4, and both loop videos (docs/rendering.md).
//
// Each step is a loopscope command line run as a child process of this binary
// (cli/child_process.h), exactly as a user would type it, so the files are the bytes those
// commands write; the drawing steps load the drawing module in their own process, and this
// one never does. One progress line on a terminal; at the end, what was written, where, and
// how long each part took.

#include <string>

#include <CLI/CLI.hpp>

namespace loopscope {

struct PaperCommandOptions {
  std::string out = "outputs/paper";
};

CLI::App* add_paper_command(CLI::App& app, PaperCommandOptions* options);
// 0 on success; when a step fails, its messages and which step it was, and 1 (2 when the
// step's was a usage error, e.g. a sweep's checkpoint left in --out); 128 + N when signal N
// interrupted it.
int paper_command(const PaperCommandOptions& options);

}  // namespace loopscope

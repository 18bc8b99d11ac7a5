#include "cli/paper_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "cli/assets.h"
#include "cli/child_process.h"
#include "cli/executable_path.h"
#include "cli/exit_code.h"
#include "sim/base/file_io.h"
#include "sim/base/number_text.h"

namespace loopscope {

CLI::App* add_paper_command(CLI::App& app, PaperCommandOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "paper",
      "Run the paper's whole job: comparison, sweep and tables, figures, videos, studies, report");
  cmd->add_option("--out", o->out, "Output directory (default outputs/paper)");
  return cmd;
}

namespace {

// One part of the job: the command lines that make some of its files, and what they are.
struct PaperPart {
  std::string name;
  std::string wrote;  // the files, relative to --out
  std::vector<ChildCommand> steps;
};

// The six configurations on the default scenario (55 vehicles, 20 obstacles, left-right,
// seed 1): the table, the same as JSON, and one trace per configuration.
PaperPart comparison_part(const std::string& out) {
  return {"comparison",
          "comparison.txt, comparison.json, traces/default.c1-c6.jsonl",
          {{{"run", "--config", "all", "--seed", "1", "--trace", out + "/traces/default.jsonl"},
            out + "/comparison.txt"},
           {{"run", "--config", "all", "--seed", "1", "--json"}, out + "/comparison.json"}}};
}

// The paper's grid, 216 runs (docs/sweep.md), afresh each time: --overwrite replaces an
// earlier job's sweep files (a sweep refuses to mix with them otherwise) and nothing else.
PaperPart sweep_part(const std::string& out) {
  return {"sweep",
          "runs.csv, vehicles.csv, summary.*, table1.*, paper-comparison.md, manifest.json",
          {{{"sweep", "--seed", "1", "--out", out, "--quiet", "--overwrite"}, ""}}};
}

// Figures 5-8 from that sweep (docs/charts.md), PNG (200 dpi) and PDF: per-vehicle travel
// time boxplots (Figure 5: 15 vehicles, 6 obstacles; Figure 6: 55, 20) and mean travel time
// per configuration with 95% CI bands (Figures 7 and 8: 6 and 20 obstacles, the paper's
// configuration order); all left-right, as in the paper.
PaperPart charts_part(const std::string& out) {
  PaperPart part{"figures 5-8", "figures/fig5_* fig6_* fig7_* fig8_* (PNG, PDF)", {}};
  const std::string fig = out + "/figures/";
  for (const std::string ext : {".png", ".pdf"}) {
    part.steps.push_back({{"plot", "boxplot", "--runs", out, "--vehicles", "15", "--obstacles", "6",
                           "-o", fig + "fig5_boxplot_15v_6obs" + ext},
                          ""});
    part.steps.push_back({{"plot", "boxplot", "--runs", out, "--vehicles", "55", "--obstacles",
                           "20", "-o", fig + "fig6_boxplot_55v_20obs" + ext},
                          ""});
    part.steps.push_back({{"plot", "lines", "--runs", out, "--obstacles", "6", "--paper-order",
                           "-o", fig + "fig7_lines_6obs" + ext},
                          ""});
    part.steps.push_back({{"plot", "lines", "--runs", out, "--obstacles", "20", "--paper-order",
                           "-o", fig + "fig8_lines_20obs" + ext},
                          ""});
  }
  return part;
}

// Figures 2 and 4 (docs/rendering.md) from a Config 4 run of the default scenario: the
// network with its obstacles and example trajectories, and the routing loop in six panels
// around the episode replay's loop finder picks; PNG, PDF and SVG.
PaperPart figures_part(const std::string& out) {
  const std::string trace = out + "/traces/config4.jsonl";
  PaperPart part{"figures 2, 4",
                 "traces/config4.jsonl, figures/fig2_* fig4_* (PNG, PDF, SVG)",
                 {{{"run", "--config", "4", "--seed", "1", "--trace", trace}, ""}}};
  for (const auto& [figure, name] :
       {std::pair<std::string, std::string>{"2", "fig2_network"}, {"4", "fig4_routing_loop"}}) {
    const std::string file = out + "/figures/" + name;
    part.steps.push_back({{"render", "figure", trace, "--figure", figure, "-o", file + ".png", "-o",
                           file + ".pdf", "-o", file + ".svg"},
                          ""});
  }
  return part;
}

// The routing loop as videos (docs/rendering.md): Config 4's clearest loop episode, the
// camera following the looping vehicle; then the same draw under Configs 4 and 6 side by side.
PaperPart videos_part(const std::string& out) {
  return {
      "loop videos",
      "loop_config4.mp4, loop_config4_vs_config6.mp4 (each with .vtt, .frames.json, .poster.png)",
      {{{"render", "loop", "--seed", "1", "-o", out + "/loop_config4.mp4", "--quiet"}, ""},
       {{"render", "loop", "--seed", "1", "--side-by-side", "-o",
         out + "/loop_config4_vs_config6.mp4", "--quiet"},
        ""}}};
}

// Beyond the paper (docs/studies.md): the paper's open questions as the studies shipped in
// the assets' studies/ folder, each one scenario key swept over its values, in name order.
PaperPart studies_part(const std::string& out) {
  PaperPart part{"studies", "studies/<study>/ (study.csv, charts, summary.md)", {}};
  const std::string dir = asset_dir() + "/studies";
  const auto is_study = [](std::string_view name) {
    return name.size() > 5 && name.substr(name.size() - 5) == ".json";
  };
  for (const std::string& file : entries_matching(dir, is_study)) {
    const std::string name = file.substr(0, file.size() - 5);
    part.steps.push_back(
        {{"study", dir + "/" + file, "--out", out + "/studies/" + name, "--quiet", "--overwrite"},
         ""});
  }
  return part;
}

// The folder as one page (docs/report.md): index.html over everything above.
PaperPart report_part(const std::string& out) {
  return {"report", "index.html", {{{"report", out, "--quiet"}, ""}}};
}

std::vector<PaperPart> paper_parts(const std::string& out) {
  return {comparison_part(out), sweep_part(out),   charts_part(out), figures_part(out),
          videos_part(out),     studies_part(out), report_part(out)};
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// "loopscope paper: 2/5 sweep, 7 s (9 s in all)" rewritten in place on stderr, only when
// stderr is a terminal; cleared when the job ends.
class PaperProgress {
 public:
  explicit PaperProgress(size_t parts) : enabled_(::isatty(2)), parts_(parts) {}
  ~PaperProgress() { clear(); }
  void start(size_t part, const std::string& name) {
    part_ = part;
    name_ = name;
    part_start_ = std::chrono::steady_clock::now();
    tick();
  }
  void tick() {
    if (!enabled_) return;
    std::fprintf(stderr, "\rloopscope paper: %zu/%zu %s, %.0f s (%.0f s in all)   ", part_ + 1,
                 parts_, name_.c_str(), seconds_since(part_start_), seconds_since(start_));
    std::fflush(stderr);
    shown_ = true;
  }
  void clear() {
    if (!shown_) return;
    std::fprintf(stderr, "\r%*s\r", 72, "");
    std::fflush(stderr);
    shown_ = false;
  }

 private:
  bool enabled_;
  bool shown_ = false;
  size_t parts_;
  size_t part_ = 0;
  std::string name_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point part_start_ = start_;
};

// A step that did not succeed: what it said, which step it was, and the exit status.
int step_failed(const PaperPart& part, const ChildCommand& step, const ChildOutcome& outcome) {
  std::cerr << outcome.err;
  const std::string what = part.name + ": " + command_text(step);
  if (outcome.exit_status > 128) {
    std::cerr << "loopscope paper: interrupted during " << what << "\n";
    return outcome.exit_status;
  }
  const std::string message = what + " failed (exit " + std::to_string(outcome.exit_status) + ")";
  // The kind only picks paper's exit status: a step's usage error stays one.
  return report_failure("paper", outcome.exit_status == kExitUsage
                                     ? Status::InvalidArgument(message)
                                     : Status::IoError(message));
}

void print_summary(const std::string& out, const std::vector<PaperPart>& parts,
                   const std::vector<double>& seconds, double total) {
  std::printf("loopscope paper: wrote %s/ in %s s\n", out.c_str(), fixed_number(total, 1).c_str());
  for (size_t k = 0; k < parts.size(); ++k) {
    std::printf("  %-13s %6s s  %s\n", parts[k].name.c_str(), fixed_number(seconds[k], 1).c_str(),
                parts[k].wrote.c_str());
  }
}

}  // namespace

int paper_command(const PaperCommandOptions& o) {
  std::string why;
  const std::string self = executable_path(&why);
  if (self.empty()) return report_failure("paper", Status::IoError(why));
  for (const char* sub : {"/traces", "/figures"}) {
    if (Status s = create_directories(o.out + sub); !s.ok()) return report_failure("paper", s);
  }
  const std::vector<PaperPart> parts = paper_parts(o.out);
  const auto start = std::chrono::steady_clock::now();
  std::vector<double> seconds;
  PaperProgress progress(parts.size());
  for (size_t k = 0; k < parts.size(); ++k) {
    const auto part_start = std::chrono::steady_clock::now();
    progress.start(k, parts[k].name);
    for (const ChildCommand& step : parts[k].steps) {
      ChildOutcome outcome;
      const Status s = run_child(
          self, step, [&progress] { progress.tick(); }, &outcome);
      if (!s.ok() || outcome.exit_status != 0) progress.clear();
      if (!s.ok()) return report_failure("paper", s.prefixed(parts[k].name + ": "));
      if (outcome.exit_status != 0) return step_failed(parts[k], step, outcome);
    }
    seconds.push_back(seconds_since(part_start));
  }
  progress.clear();
  print_summary(o.out, parts, seconds, seconds_since(start));
  return 0;
}

}  // namespace loopscope

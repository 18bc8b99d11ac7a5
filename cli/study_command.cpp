#include "cli/study_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "cli/assets.h"
#include "cli/exit_code.h"
#include "cli/render_module.h"
#include "cli/render_module_loader.h"
#include "sim/base/file_io.h"
#include "sim/base/output_folder.h"
#include "sim/base/thread_count.h"
#include "sim/io/network_files.h"
#include "sim/sweep/runner.h"
#include "sim/sweep/study.h"

namespace loopscope {

namespace {

// The charts a study draws: its six headline metrics, and the harm of false reports when
// there is any (plot lines --study's metric names).
struct StudyChart {
  const char* metric;  // --metric
  const char* file;    // DIR/<file>.png and .pdf
  size_t index;        // into study_metrics()
};
constexpr StudyChart kCharts[] = {
    {"travel", "travel", 0},
    {"wait", "wait", 1},
    {"recalculations", "recalculations", 2},
    {"repeat-encounters", "repeat_encounters", 3},
    {"success", "success", 4},
    {"messages", "messages", 5},
    {"detour", "detour", 7},
    {"false-avoidances", "false_avoidances", 8},
};

// Draws one chart through the drawing module: `loopscope plot lines --study DIR ...`.
int draw_chart(const std::string& dir, const std::string& title, const StudyChart& chart,
               const char* ext) {
  std::vector<std::string> args = {"loopscope",
                                   kPlotCommand.name,
                                   "lines",
                                   "--study",
                                   dir,
                                   "--metric",
                                   chart.metric,
                                   "--title",
                                   title,
                                   "-o",
                                   dir + "/" + chart.file + "." + ext};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  return run_render_module(static_cast<int>(args.size()), argv.data());
}

Status load_study_network(const StudySpec& spec, Network* network) {
  const std::string path = spec.base.network.empty() ? default_network_path() : spec.base.network;
  return load_network(path, network);
}

// The files a study writes in its folder: study.csv, summary.md and its charts.
bool is_study_file(std::string_view name) {
  if (name == "study.csv" || name == "summary.md") return true;
  for (const StudyChart& chart : kCharts) {
    for (const char* ext : {".png", ".pdf"}) {
      if (name == std::string(chart.file) + ext) return true;
    }
  }
  return false;
}

// A folder that holds files would mix them with this study's (another study's harm charts
// beside this one's results): refused unless `overwrite`, which removes a study's files only.
Status prepare_study_folder(const std::string& dir, bool overwrite) {
  return prepare_output_folder(dir, overwrite, is_study_file,
                               "an earlier run's files would mix with this study's (--overwrite "
                               "removes study.csv, summary.md and the charts there and keeps the "
                               "rest)");
}

}  // namespace

CLI::App* add_study_command(CLI::App& app, StudyCommandOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "study", "Sweep one scenario parameter over its values: study.csv, charts, summary.md");
  cmd->add_option("study", o->study, "The study file (docs/studies.md)")->required();
  cmd->add_option("--out", o->out, "Output directory (default outputs/studies/<study name>)");
  cmd->add_option("--threads", o->threads, "Worker threads; 0: one per core")
      ->check(CLI::Range(0, 4096));
  cmd->add_flag("--no-charts", o->no_charts, "Write study.csv and summary.md only");
  cmd->add_flag("--quiet", o->quiet, "Print nothing on success");
  cmd->add_flag("--overwrite", o->overwrite,
                "Write into a folder that is not empty: a study's files there are removed first");
  return cmd;
}

int study_command(const StudyCommandOptions& o) {
  StudySpec spec;
  if (Status s = load_study_file(o.study, &spec); !s.ok()) return report_failure("study", s);
  Network network;
  if (Status s = load_study_network(spec, &network); !s.ok()) return report_failure("study", s);
  const std::string out =
      o.out.empty() ? "outputs/studies/" + std::filesystem::path(o.study).stem().string() : o.out;
  if (Status s = prepare_study_folder(out, o.overwrite); !s.ok()) {
    return report_failure("study", s);
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<StudyPoint> points;
  StudyRunOptions run;
  run.threads = o.threads;
  if (Status s = run_study(network, spec, run, &points); !s.ok()) {
    return report_failure("study", s.prefixed(o.study + ": "));
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Status s = create_directories(out);
  if (s.ok()) s = write_file(out + "/study.csv", study_csv(spec, points));
  if (s.ok()) s = write_file(out + "/summary.md", study_summary_md(spec, points));
  if (!s.ok()) return report_failure("study", s);
  if (!o.quiet) {
    const int threads =
        threads_for_items(o.threads, static_cast<int64_t>(spec.values.size()) * spec.trials);
    std::printf("study: %lld runs on %d thread%s in %.2f s\nwrote %s/study.csv, %s/summary.md\n",
                static_cast<long long>(spec.run_count()), threads, threads == 1 ? "" : "s", seconds,
                out.c_str(), out.c_str());
    std::fflush(stdout);
  }
  if (o.no_charts) return 0;
  const bool harm = spec.base.spec.attackers > 0 || spec.parameter == "trust.attackers" ||
                    spec.series_key == "trust.attackers";
  for (const StudyChart& chart : kCharts) {
    if (chart.index >= 6 && !harm) continue;
    for (const char* ext : {"png", "pdf"}) {
      if (const int rc = draw_chart(out, spec.title, chart, ext); rc != 0) return rc;
    }
  }
  return 0;
}

}  // namespace loopscope

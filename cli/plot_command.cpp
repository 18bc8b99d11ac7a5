#include "cli/plot_command.h"

#include <algorithm>
#include <iostream>
#include <vector>

#include "cli/assets.h"
#include "cli/command_line.h"
#include "cli/exit_code.h"
#include "cli/render_module.h"
#include "render/cairo/cairo_canvas.h"
#include "render/cairo/figure_file.h"
#include "render/charts/study_chart_data.h"
#include "render/charts/sweep_chart_data.h"
#include "sim/sweep/grid.h"

namespace loopscope {

namespace {

void add_common_options(CLI::App* cmd, PlotCommandOptions* o) {
  cmd->add_option("--runs", o->runs, "The sweep's output directory (runs.csv, vehicles.csv)")
      ->capture_default_str();
  cmd->add_option("-o,--output", o->output, "Output file: .png, .svg or .pdf")->required();
  cmd->add_option("--metric", o->metric,
                  "travel, wait, recalculations, encounters, "
                  "repeat-encounters, backtracks or distance")
      ->capture_default_str();
  cmd->add_option("--obstacles", o->obstacles, "Obstacle count of the scenario")
      ->check(number_range(0, 100000000))
      ->capture_default_str();
  cmd->add_option("--pattern", o->pattern, "Trip pattern")
      ->check(CLI::IsMember({"left-right", "random", "od"}))
      ->capture_default_str();
  cmd->add_option("--configs", o->configs, "Configurations to show: all or a list of 1..6");
  cmd->add_flag("--paper-order", o->paper_order,
                "Order the configurations as the paper's Table I and Figures 7-8 (1,2,3,5,4,6)");
  cmd->add_option("--title", o->title, "Replace the generated title (--title \"\" removes it)");
  cmd->add_option("--width", o->width_in, "Figure width in inches")
      ->check(number_range(1.0, 100.0))
      ->capture_default_str();
  cmd->add_option("--height", o->height_in, "Figure height in inches")
      ->check(number_range(1.0, 100.0))
      ->capture_default_str();
  cmd->add_option("--dpi", o->dpi, "PNG resolution in pixels an inch")
      ->check(number_range(10.0, 2400.0))
      ->capture_default_str();
  cmd->add_option("--width-px", o->width_px, "PNG width in pixels (instead of --dpi)")
      ->check(number_range(16, 30000));
}

// The checks CLI11 cannot make: 2 (usage) with a message on failure, else 0.
int check_usage(const char* command, const PlotCommandOptions& o, ChartMetric* metric,
                std::vector<int>* configs) {
  FigureFormat format;
  if (Status s = figure_format_for_path(o.output, &format); !s.ok()) {
    std::cerr << "loopscope plot " << command << ": --output " << s.message() << "\n";
    return 2;
  }
  if (!parse_chart_metric(o.metric, metric)) {
    std::cerr << "loopscope plot " << command << ": --metric: '" << o.metric << "' is not one of "
              << chart_metric_names() << "\n";
    return 2;
  }
  configs->clear();
  if (!o.configs.empty()) {
    if (Status s = parse_config_list(o.configs, configs); !s.ok()) {
      std::cerr << "loopscope plot " << command << ": --" << s.message() << "\n";
      return 2;
    }
    for (size_t i = 0; i < configs->size(); ++i) {
      const int c = (*configs)[i];
      if (c < 1 || c > 6 ||
          std::find(configs->begin(), configs->begin() + i, c) != configs->begin() + i) {
        std::cerr << "loopscope plot " << command << ": --configs: " << c
                  << (c < 1 || c > 6 ? " is not a configuration (1..6)" : " is listed twice")
                  << "\n";
        return 2;
      }
    }
  }
  return 0;
}

int load_fonts(const char* command, FontSet* fonts) {
  if (Status s = load_font_set(asset_dir() + "/fonts", fonts); !s.ok()) {
    return report_failure(std::string("plot ") + command, s);
  }
  return 0;
}

int write_figure(const char* command, const DrawList& list, const FontSet& fonts,
                 const PlotCommandOptions& o) {
  CairoCanvas canvas(fonts);
  FigureFileOptions file;
  file.dpi = o.dpi;
  file.width_px = o.width_px;
  if (Status s = write_figure_file(canvas, list, o.output, file); !s.ok()) {
    return report_failure(std::string("plot ") + command, s);
  }
  std::cerr << "wrote " << o.output << "\n";
  return 0;
}

Pattern pattern_of(const std::string& name) {
  Pattern p = Pattern::kLeftRight;
  parse_pattern(name, &p);  // CLI11 has checked the name
  return p;
}

}  // namespace

PlotCommand add_plot_command(CLI::App& app, PlotCommandOptions* o) {
  CLI::App* plot = app.add_subcommand(kPlotCommand.name, kPlotCommand.description);
  plot->require_subcommand(1);
  PlotCommand out;
  out.boxplot = plot->add_subcommand(
      "boxplot", "Per-vehicle distribution per configuration in one scenario (Figures 5-6)");
  add_common_options(out.boxplot, o);
  out.boxplot->add_option("--vehicles", o->vehicles, "Vehicle count of the scenario (default 55)");
  out.boxplot->add_option("--trial", o->trial, "Only this trial (default: every trial, pooled)")
      ->check(number_range(0, 1000000000));
  out.boxplot->add_flag("--no-mean", o->no_mean, "Leave out the mean markers");
  out.boxplot->add_flag("--no-counts", o->no_counts, "Leave out the sample sizes");

  out.lines = plot->add_subcommand(
      "lines", "Mean over trials per configuration, one line per vehicle count (Figures 7-8)");
  add_common_options(out.lines, o);
  out.lines->add_option("--vehicles", o->vehicles,
                        "Vehicle counts, one line each, e.g. 15,35,55 (default: all)");
  out.lines
      ->add_option("--ci", o->ci,
                   "How the 95% confidence intervals are drawn: auto (dodged error bars when "
                   "the lines' intervals overlap, else bands), bands, bars or none")
      ->check(CLI::IsMember({"auto", "bands", "bars", "none"}));
  out.lines->add_flag("--no-bands", o->no_bands, "The same as --ci none");
  out.lines->add_option("--study", o->study,
                        "A study's output directory (study.csv, docs/studies.md) instead of a "
                        "sweep's: the chart of --metric over the study's parameter (travel, "
                        "wait, recalculations, repeat-encounters, success, messages, encounters, "
                        "detour, false-avoidances)");
  return out;
}

namespace {

// A study's chart (docs/studies.md): --metric over the study's parameter, one line per
// configuration (and series value), with 95% confidence bands.
int plot_study_chart(const PlotCommandOptions& o) {
  static constexpr const char* kNames[] = {
      "travel",   "wait",       "recalculations", "repeat-encounters", "success",
      "messages", "encounters", "detour",         "false-avoidances"};
  static_assert(std::size(kNames) == 9, "one name per study metric (sim/sweep/study.h)");
  const auto it = std::find(std::begin(kNames), std::end(kNames), o.metric);
  if (it == std::end(kNames)) {
    std::cerr << "loopscope plot lines: --metric: '" << o.metric
              << "' is not a study metric (travel, wait, recalculations, repeat-encounters, "
                 "success, messages, encounters, detour, false-avoidances)\n";
    return 2;
  }
  FigureFormat format;
  if (Status s = figure_format_for_path(o.output, &format); !s.ok()) {
    std::cerr << "loopscope plot lines: --output " << s.message() << "\n";
    return 2;
  }
  std::vector<StudyChartRow> rows;
  if (Status s = read_study_csv(o.study + "/study.csv", &rows); !s.ok()) {
    return report_failure("plot lines", s);
  }
  LineChartSpec spec =
      make_study_chart(rows, static_cast<size_t>(it - std::begin(kNames)), o.title.value_or(""));
  if (o.title && o.title->empty()) spec.title.clear();
  // As for a sweep's lines: error bars, dodged, where bands would merge (--ci auto).
  const std::string ci = o.no_bands ? "none" : o.ci;
  const bool bars = ci == "bars" || (ci == "auto" && intervals_overlap(spec));
  spec.ci = ci == "none" ? CiStyle::kNone : bars ? CiStyle::kBars : CiStyle::kBands;
  spec.dodge = bars;
  spec.width_in = o.width_in;
  spec.height_in = o.height_in;
  FontSet fonts;
  if (int rc = load_fonts("lines", &fonts); rc != 0) return rc;
  return write_figure("lines", build_line_chart(spec, fonts), fonts, o);
}

}  // namespace

int plot_boxplot_command(const PlotCommandOptions& o) {
  ChartMetric metric;
  BoxplotSelection sel;
  if (int rc = check_usage("boxplot", o, &metric, &sel.configs); rc != 0) return rc;
  if (!o.vehicles.empty()) {
    std::vector<int> counts;
    if (Status s = parse_int_list(o.vehicles, "--vehicles", &counts);
        !s.ok() || counts.size() != 1 || counts[0] < 1) {
      std::cerr << "loopscope plot boxplot: --vehicles: one vehicle count >= 1, got '" << o.vehicles
                << "'\n";
      return 2;
    }
    sel.vehicles = counts[0];
  }
  sel.obstacles = o.obstacles;
  sel.pattern = pattern_of(o.pattern);
  sel.trial = o.trial;
  sel.order = o.paper_order ? ConfigOrder::kPaper : ConfigOrder::kNumeric;

  const std::string path = o.runs + "/vehicles.csv";
  std::vector<SweepSample> samples;
  BoxplotSpec spec;
  Status s = read_vehicle_samples(path, metric, &samples);
  if (s.ok()) s = make_sweep_boxplot(samples, metric, sel, path, &spec);
  if (!s.ok()) return report_failure("plot boxplot", s);
  if (o.title) spec.title = *o.title;
  spec.show_mean = !o.no_mean;
  spec.show_counts = !o.no_counts;
  spec.width_in = o.width_in;
  spec.height_in = o.height_in;
  FontSet fonts;
  if (int rc = load_fonts("boxplot", &fonts); rc != 0) return rc;
  return write_figure("boxplot", build_boxplot(spec, fonts), fonts, o);
}

int plot_lines_command(const PlotCommandOptions& o) {
  if (!o.study.empty()) return plot_study_chart(o);
  ChartMetric metric;
  LineSelection sel;
  if (int rc = check_usage("lines", o, &metric, &sel.configs); rc != 0) return rc;
  if (!o.vehicles.empty()) {
    if (Status s = parse_int_list(o.vehicles, "--vehicles", &sel.vehicles); !s.ok()) {
      std::cerr << "loopscope plot lines: " << s.message() << "\n";
      return 2;
    }
  }
  sel.obstacles = o.obstacles;
  sel.pattern = pattern_of(o.pattern);
  sel.order = o.paper_order ? ConfigOrder::kPaper : ConfigOrder::kNumeric;
  using Ci = LineSelection::Ci;
  sel.ci = o.no_bands        ? Ci::kNone
           : o.ci == "bands" ? Ci::kBands
           : o.ci == "bars"  ? Ci::kBars
           : o.ci == "none"  ? Ci::kNone
                             : Ci::kAuto;

  const std::string path = o.runs + "/runs.csv";
  std::vector<SweepSample> samples;
  LineChartSpec spec;
  Status s = read_run_samples(path, metric, &samples);
  if (s.ok()) s = make_sweep_line_chart(samples, metric, sel, path, &spec);
  if (!s.ok()) return report_failure("plot lines", s);
  if (o.title) spec.title = *o.title;
  spec.width_in = o.width_in;
  spec.height_in = o.height_in;
  FontSet fonts;
  if (int rc = load_fonts("lines", &fonts); rc != 0) return rc;
  return write_figure("lines", build_line_chart(spec, fonts), fonts, o);
}

}  // namespace loopscope

#include "cli/report_page.h"

#include <cmath>
#include <cstdio>

#include "sim/config.h"

namespace loopscope {

namespace {

// Plain, readable, printable; no web fonts (no network), the system's sans-serif.
constexpr const char* kStyle = R"(
body { font-family: "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; max-width: 72rem;
       margin: 2rem auto; padding: 0 1.5rem; color: #1f2933; line-height: 1.45; }
h1 { font-size: 1.7rem; margin-bottom: 0.2rem; }
h2 { font-size: 1.3rem; margin-top: 2.4rem; border-bottom: 1px solid #d8dde3; }
h3 { font-size: 1.05rem; margin-top: 1.6rem; }
nav a { margin-right: 1rem; }
table { border-collapse: collapse; margin: 0.8rem 0; font-size: 0.86rem; }
th, td { border: 1px solid #d8dde3; padding: 0.22rem 0.5rem; }
th { background: #f3f5f7; text-align: left; }
td.n { text-align: right; font-variant-numeric: tabular-nums; }
td.paper { color: #52606d; }
.holds { color: #046c4e; font-weight: bold; }
.fails { color: #b42318; font-weight: bold; }
.untestable { color: #52606d; }
figure { margin: 1.2rem 0; }
figure img, figure video { max-width: 100%; height: auto; border: 1px solid #d8dde3; }
figcaption { font-size: 0.9rem; color: #3e4c59; margin-top: 0.3rem; }
code, pre { font-family: "DejaVu Sans Mono", Menlo, monospace; font-size: 0.85rem; }
pre { background: #f3f5f7; padding: 0.6rem; overflow-x: auto; }
.muted { color: #52606d; font-size: 0.9rem; }
)";

std::string fixed(double v, int decimals) {
  if (std::isnan(v)) return "n/a";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string mean_ci(const MeanCi& m, int decimals) {
  std::string s = fixed(m.mean, decimals);
  if (!std::isnan(m.lo)) s += " [" + fixed(m.lo, decimals) + ", " + fixed(m.hi, decimals) + "]";
  return s;
}

std::string cell(const std::string& text, const char* cls = "n") {
  return std::string("<td class=\"") + cls + "\">" + html_text(text) + "</td>";
}

std::string link(const std::string& path, const std::string& text) {
  return "<a href=\"" + html_href(path) + "\">" + html_text(text) + "</a>";
}

// Whether the page may link `path`: a file of the folder it lists (report_command.cpp lists
// only files that are there).
bool has_file(const ReportInputs& in, const std::string& path) {
  for (const ReportFile& f : in.files) {
    if (f.path == path) return true;
  }
  return false;
}

std::string config_label(int config, const std::string& name) {
  return std::to_string(config) + ". " + name;
}

std::string config_name(int config) {
  return config >= 1 && config <= kConfigCount ? config_by_id(config).name : "?";
}

void table2(const ReportInputs& in, std::string* out) {
  *out +=
      "<h2 id=\"table2\">Table II: over all conditions</h2>\n"
      "<p class=\"muted\">Ours: the mean per vehicle over trials and its 95% confidence "
      "interval over trials (Student t). Paper: its Table II.</p>\n<table>\n<tr><th>"
      "Configuration</th><th>Travel (s) ours</th><th>paper</th><th>Wait (s) ours</th>"
      "<th>paper</th><th>Recalculations ours</th><th>paper</th></tr>\n";
  for (int config : paper_column_order(in.tables.grid.configs)) {
    const ConfigSummary* s = in.tables.find_summary(config);
    if (!s) continue;
    const PaperValues& p = in.paper.table2[static_cast<size_t>(config - 1)];
    *out += "<tr>" + cell(config_label(config, config_name(config)), "") +
            cell(mean_ci(s->metrics[kTravel], 2)) + cell(fixed(p.travel_s, 2), "n paper") +
            cell(mean_ci(s->metrics[kWait], 2)) + cell(fixed(p.wait_s, 2), "n paper") +
            cell(mean_ci(s->metrics[kRecalculations], 2)) +
            cell(fixed(p.recalculations, 2), "n paper") + "</tr>\n";
  }
  *out +=
      "</table>\n<table>\n<tr><th>Comparison</th><th>Travel ours</th><th>paper</th>"
      "<th>Wait ours</th><th>paper</th><th>Recalculations ours</th><th>paper</th></tr>\n";
  for (const ConfigComparison& c : in.tables.comparisons) {
    const PaperValues& a = in.paper.table2[static_cast<size_t>(c.config - 1)];
    const PaperValues& b = in.paper.table2[static_cast<size_t>(c.baseline - 1)];
    const auto pct = [](double v) {
      return std::isnan(v) ? "-" : (v >= 0 ? "+" : "") + fixed(v, 1) + "%";
    };
    *out += "<tr>" +
            cell("Config " + std::to_string(c.config) + " vs Config " + std::to_string(c.baseline),
                 "") +
            cell(pct(c.percent[kTravel])) +
            cell(pct(percent_change(a.travel_s, b.travel_s)), "n paper") +
            cell(pct(c.percent[kWait])) + cell(pct(percent_change(a.wait_s, b.wait_s)), "n paper") +
            cell(pct(c.percent[kRecalculations])) +
            cell(pct(percent_change(a.recalculations, b.recalculations)), "n paper") + "</tr>\n";
  }
  *out += "</table>\n";
}

void table1(const ReportInputs& in, std::string* out) {
  *out +=
      "<h2 id=\"table1\">Table I: every condition</h2>\n<table>\n<tr><th>Vehicles</th>"
      "<th>Obstacles</th><th>Pattern</th><th>Configuration</th><th>Travel (s) ours</th>"
      "<th>paper</th><th>Wait (s) ours</th><th>paper</th><th>Recalculations ours</th>"
      "<th>paper</th></tr>\n";
  for (const ConditionStats& c : in.tables.conditions) {
    const PaperRow* row = in.paper.find(c.vehicles, c.obstacles, c.pattern);
    const auto paper = [&](double PaperValues::*field) {
      return row ? fixed(row->configs[static_cast<size_t>(c.config - 1)].*field, 1) : "-";
    };
    *out += "<tr>" + cell(std::to_string(c.vehicles)) + cell(std::to_string(c.obstacles)) +
            cell(pattern_name(c.pattern), "") +
            cell(std::to_string(c.config) + " " + paper_config_label(c.config), "") +
            cell(mean_ci(c.metrics[kTravel], 1)) + cell(paper(&PaperValues::travel_s), "n paper") +
            cell(mean_ci(c.metrics[kWait], 1)) + cell(paper(&PaperValues::wait_s), "n paper") +
            cell(mean_ci(c.metrics[kRecalculations], 1)) +
            cell(paper(&PaperValues::recalculations), "n paper") + "</tr>\n";
  }
  *out += "</table>\n";
}

std::string verdict_cell(const Finding& f) {
  const char* cls = f.verdict == Verdict::kHolds         ? "holds"
                    : f.verdict == Verdict::kDoesNotHold ? "fails"
                                                         : "untestable";
  return std::string("<td><span class=\"") + cls + "\">" + verdict_name(f.verdict) +
         "</span>: " + html_text(f.evidence) + "</td>";
}

void findings(const ReportInputs& in, std::string* out) {
  int testable = 0, holding = 0;
  for (const Finding& f : in.ours) {
    testable += f.verdict != Verdict::kNotTestable ? 1 : 0;
    holding += f.verdict == Verdict::kHolds ? 1 : 0;
  }
  *out += "<h2 id=\"findings\">The paper's findings</h2>\n<p>On our data " +
          std::to_string(holding) + " of " + std::to_string(testable) +
          " testable findings hold. Each is also checked on the paper's own numbers.</p>\n"
          "<table>\n<tr><th>#</th><th>Finding (where the paper says it)</th>"
          "<th>On the paper's numbers</th><th>On ours</th></tr>\n";
  for (size_t k = 0; k < in.ours.size(); ++k) {
    const Finding& f = in.ours[k];
    *out += "<tr><td>" + html_text(f.id) + "</td><td>" + html_text(f.claim) +
            " <span class=\"muted\">(" + html_text(f.source) + ")</span></td>" +
            (k < in.papers.size() ? verdict_cell(in.papers[k]) : std::string("<td>-</td>")) +
            verdict_cell(f) + "</tr>\n";
  }
  *out += "</table>\n";
}

void figures(const ReportInputs& in, std::string* out) {
  *out += "<h2 id=\"figures\">Figures</h2>\n";
  if (in.figures.empty()) *out += "<p class=\"muted\">No figures in this folder.</p>\n";
  for (const ReportFigure& f : in.figures) {
    *out += "<figure>\n<img src=\"" + html_href(f.file) + "\" alt=\"" + html_text(f.title) +
            "\">\n<figcaption><b>" + html_text(f.title) + "</b>. " + html_text(f.caption);
    for (const std::string& other : f.other_formats) *out += " " + link(other, other);
    *out += "</figcaption>\n</figure>\n";
  }
}

void videos(const ReportInputs& in, std::string* out) {
  *out += "<h2 id=\"videos\">The routing loop on video</h2>\n";
  if (in.videos.empty()) *out += "<p class=\"muted\">No loop videos in this folder.</p>\n";
  for (const ReportVideo& v : in.videos) {
    const double duration = v.fps > 0 ? v.frames / v.fps : 0.0;
    *out += "<figure>\n<video controls preload=\"metadata\" width=\"" + std::to_string(v.width) +
            "\" height=\"" + std::to_string(v.height) + "\"" +
            (v.poster.empty() ? "" : " poster=\"" + html_href(v.poster) + "\"") + " data-width=\"" +
            std::to_string(v.width) + "\" data-height=\"" + std::to_string(v.height) +
            "\" data-frames=\"" + std::to_string(v.frames) + "\" data-fps=\"" + fixed(v.fps, 3) +
            "\">\n<source src=\"" + html_href(v.file) + "\" type=\"video/mp4\">\n";
    if (!v.subtitles.empty()) {
      *out += "<track kind=\"captions\" src=\"" + html_href(v.subtitles) +
              "\" srclang=\"en\" label=\"What happens\" default>\n";
    }
    *out += "Your browser plays no MP4 here: " + link(v.file, v.file) +
            ".\n</video>\n<figcaption><b>" + html_text(v.title) + "</b>. " + html_text(v.caption) +
            " " + std::to_string(v.width) + "x" + std::to_string(v.height) + ", " +
            std::to_string(v.frames) + " frames at " + fixed(v.fps, 0) + " fps (" +
            fixed(duration, 2) + " s). " + link(v.file, v.file);
    if (!v.subtitles.empty()) *out += ", " + link(v.subtitles, "subtitles (WebVTT)");
    *out += ", " + link(v.manifest, "frame manifest") + ".<br><code>" + html_text(v.command) +
            "</code></figcaption>\n</figure>\n";
  }
}

void default_runs(const ReportInputs& in, std::string* out) {
  *out += "<h2 id=\"default\">The default scenario under the six configurations</h2>\n";
  if (in.runs.empty()) {
    *out += "<p class=\"muted\">No comparison.json in this folder.</p>\n";
    return;
  }
  *out += "<p>" + html_text(in.default_scenario) + " (" +
          link("comparison.json", "comparison.json") +
          (has_file(in, "comparison.txt") ? ", " + link("comparison.txt", "comparison.txt") : "") +
          "): means a vehicle.</p>\n<table>\n"
          "<tr><th>Configuration</th><th>Travel (s)</th><th>Wait (s)</th><th>Recalculations</th>"
          "<th>Encounters</th><th>Repeat encounters</th><th>Arrived</th><th>Messages</th></tr>\n";
  for (const ReportRun& r : in.runs) {
    *out += "<tr>" + cell(config_label(r.config, r.name), "") + cell(fixed(r.travel_s, 2)) +
            cell(fixed(r.wait_s, 2)) + cell(fixed(r.recalculations, 2)) +
            cell(fixed(r.encounters, 2)) + cell(fixed(r.repeat_encounters, 2)) +
            cell(fixed(100.0 * r.success_rate, 1) + "%") + cell(std::to_string(r.messages)) +
            "</tr>\n";
  }
  *out += "</table>\n";
}

void memory_diff(const ReportInputs& in, std::string* out) {
  if (!in.memory_diff) return;
  const TraceDiff& d = *in.memory_diff;
  *out += "<h3 id=\"memory\">What memory changes: Config 4 against Config 6</h3>\n<p>" +
          link(d.a_path, d.a_path) + " against " + link(d.b_path, d.b_path) +
          " (<code>loopscope replay diff</code>): the same draw, ";
  if (d.events_differ) {
    *out += "parting at line " + std::to_string(d.a_first.line) + " (t = " + fixed(d.a_first.t, 1) +
            " s).</p>\n<pre>A: " +
            html_text(d.a_first.ended ? "(its events end here)" : d.a_first.text) +
            "\nB: " + html_text(d.b_first.ended ? "(its events end here)" : d.b_first.text) +
            "</pre>\n";
  } else {
    *out += "with the same events.</p>\n";
  }
  int only_a = 0, only_b = 0;
  for (const LoopOnlyIn& l : d.loops) (l.in_a ? only_a : only_b) += 1;
  *out += "<p>" + std::to_string(d.vehicles.size()) +
          " vehicles travel differently. Routing "
          "loops: " +
          std::to_string(d.a_loops) + " episodes under Config " + std::to_string(d.a_config.id) +
          ", " + std::to_string(d.b_loops) + " under Config " + std::to_string(d.b_config.id) +
          " (" + std::to_string(only_a) + " only in the first, " + std::to_string(only_b) +
          " only in the second).";
  if (d.summaries) {
    *out += " Mean travel " + fixed(d.a_total.mean_travel_s, 2) + " s against " +
            fixed(d.b_total.mean_travel_s, 2) + " s; repeat encounters " +
            fixed(d.a_total.mean_repeat_encounters, 2) + " against " +
            fixed(d.b_total.mean_repeat_encounters, 2) + " a vehicle; arrived " +
            fixed(100.0 * d.a_total.success_rate, 1) + "% against " +
            fixed(100.0 * d.b_total.success_rate, 1) + "%.";
  }
  *out += "</p>\n";
}

bool is_image(const std::string& path) {
  const auto ends = [&](const char* ext) {
    const std::string e(ext);
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  return ends(".png") || ends(".svg") || ends(".jpg");
}

void studies(const ReportInputs& in, std::string* out) {
  if (in.studies.empty()) return;
  *out += "<h2 id=\"studies\">Studies</h2>\n<p>The folder's <code>studies/</code>:</p>\n";
  std::string links;
  for (const std::string& f : in.studies) {
    if (is_image(f)) {
      *out += "<figure><img src=\"" + html_href(f) + "\" alt=\"" + html_text(f) +
              "\"><figcaption>" + link(f, f) + "</figcaption></figure>\n";
    } else {
      links += "<li>" + link(f, f) + "</li>\n";
    }
  }
  if (!links.empty()) *out += "<ul>\n" + links + "</ul>\n";
}

std::string list_text(const std::vector<int>& values) {
  std::string s = "{";
  for (size_t k = 0; k < values.size(); ++k) s += (k ? ", " : "") + std::to_string(values[k]);
  return s + "}";
}

// "vehicles {15, 35, 55} x obstacles {6, 20} x patterns {left-right, random} x configurations
// {1, ..., 6}, 3 trials"
std::string grid_text(const SweepGrid& g) {
  std::string patterns = "{";
  for (size_t k = 0; k < g.patterns.size(); ++k) {
    patterns += std::string(k ? ", " : "") + pattern_name(g.patterns[k]);
  }
  return "vehicles " + list_text(g.vehicles) + " x obstacles " + list_text(g.obstacles) +
         " x patterns " + patterns + "} x configurations " + list_text(g.configs) + ", " +
         std::to_string(g.trials) + (g.trials == 1 ? " trial" : " trials");
}

void provenance(const ReportInputs& in, std::string* out) {
  const SweepManifest& m = in.manifest;
  *out += "<h2 id=\"provenance\">Provenance</h2>\n<p>This page: loopscope " +
          html_text(LOOPSCOPE_VERSION) + ". The sweep: loopscope " +
          html_text(m.loopscope_version) + ", master seed " + std::to_string(m.seed) +
          ", network " + html_text(m.network_name) + " (" + std::to_string(m.network_nodes) +
          " nodes, " + std::to_string(m.network_arcs) + " arcs, " +
          html_text(m.network_fingerprint) + "), " + std::to_string(m.grid.run_count()) +
          " runs: " + html_text(grid_text(m.grid)) + " (" + link("manifest.json", "manifest.json") +
          ").</p>\n<p>Made by:</p>\n<pre>";
  for (const std::string& c : in.commands) *out += html_text(c) + "\n";
  *out += "</pre>\n<table>\n<tr><th>File</th><th>Bytes</th><th>SHA-256</th></tr>\n";
  for (const ReportFile& f : in.files) {
    *out += "<tr><td>" + link(f.path, f.path) + "</td>" + cell(std::to_string(f.bytes)) +
            "<td><code>" + f.sha256 + "</code></td></tr>\n";
  }
  *out += "</table>\n";
}

}  // namespace

std::string html_text(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string html_href(const std::string& path) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : path) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '/' || c == '.' || c == '-' || c == '_' || c == '~' || c == '#';
    if (plain) {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

std::string report_html(const ReportInputs& in) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<link rel=\"icon\" href=\"data:,\">\n"
      "<title>loopscope: routing loops and Object Memory Management</title>\n<style>";
  out += kStyle;
  out +=
      "</style>\n</head>\n<body>\n<h1>Routing loops and Object Memory Management: a "
      "reproduction</h1>\n<p class=\"muted\">loopscope " +
      html_text(LOOPSCOPE_VERSION) +
      " reproduces KM Khalid Saifullah and Daniel Palmer, <i>Multi-Agent Coordination in "
      "Autonomous Vehicle Routing: A Simulation-Based Study of Communication, Memory, and "
      "Routing Loops</i> (The College of Wooster). Vehicles that reroute around obstacles "
      "without remembering them loop (Config 4); a shared memory of obstacles (Config 6) "
      "ends the loops.</p>\n<nav><a href=\"#table2\">Table II</a><a href=\"#table1\">Table I"
      "</a><a href=\"#findings\">Findings</a><a href=\"#figures\">Figures</a><a href=\"#videos"
      "\">Videos</a><a href=\"#default\">Default scenario</a>" +
      std::string(in.studies.empty() ? "" : "<a href=\"#studies\">Studies</a>") +
      "<a href=\"#provenance\">Provenance</a></nav>\n";
  table2(in, &out);
  table1(in, &out);
  findings(in, &out);
  figures(in, &out);
  videos(in, &out);
  default_runs(in, &out);
  memory_diff(in, &out);
  studies(in, &out);
  provenance(in, &out);
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace loopscope

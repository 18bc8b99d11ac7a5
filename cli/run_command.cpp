#include "cli/run_command.h"

#include "cli/command_line.h"
#include "cli/exit_code.h"
#include "sim/base/json_text.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <vector>

#include <nlohmann/json.hpp>

#include "replay/clip.h"
#include "sim/base/file_io.h"
#include "sim/base/thread_count.h"
#include "sim/engine.h"
#include "sim/io/trace_format.h"
#include "sim/io/trace_writer.h"
#include "sim/node_names.h"
#include "sim/sweep/records.h"

namespace loopscope {

CLI::App* add_run_command(CLI::App& app, RunCommandOptions* o) {
  CLI::App* cmd =
      app.add_subcommand("run", "Simulate one scenario under one or all configurations");
  add_scenario_options(cmd, &o->scenario);
  add_scenario_file_options(cmd, &o->scenario);
  cmd->add_flag("--print-scenario", o->print_scenario,
                "Print the resolved scenario (file, flags and --set applied) as a scenario file "
                "and run nothing");
  cmd->add_option("--config", o->config, "Configuration 1..6, or all")
      ->check(CLI::IsMember({"1", "2", "3", "4", "5", "6", "all"}));
  CLI::Option* trace =
      cmd->add_option("--trace", o->trace,
                      "Write the event trace (JSON Lines; gzip when it ends in .gz); with --config "
                      "all, one file per configuration named <stem>.c<N><ext>");
  cmd->add_option("--trace-vehicles", o->trace_vehicles,
                  "Keep only these vehicles' events in the trace (3,8), as a clip does "
                  "(docs/trace.md)")
      ->delimiter(',')
      ->check(CLI::NonNegativeNumber)
      ->needs(trace);
  cmd->add_flag("--no-receive-events", o->no_receive_events, "Leave receive events out of traces");
  cmd->add_flag("--json", o->json, "Print a machine-readable summary");
  cmd->add_option("--csv", o->csv,
                  "Write every vehicle's results as CSV, the columns of a sweep's vehicles.csv");
  cmd->add_option("--threads", o->threads,
                  "Threads that plan the recalculations one report causes (results are the same "
                  "on any number); 0: one per core")
      ->check(number_range(0, 256));
  return cmd;
}

namespace {

std::string trace_path_for(const std::string& path, int config_id, bool several) {
  if (!several) return path;
  const size_t slash = path.find_last_of('/');
  size_t dot = path.find_last_of('.');
  // t.jsonl.gz -> t.c1.jsonl.gz: the suffix goes before both extensions.
  if (dot != std::string::npos && path.compare(dot, std::string::npos, ".gz") == 0 && dot > 0) {
    const size_t inner = path.find_last_of('.', dot - 1);
    if (inner != std::string::npos && (slash == std::string::npos || inner > slash)) dot = inner;
  }
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  const std::string suffix = ".c" + std::to_string(config_id);
  return has_ext ? path.substr(0, dot) + suffix + path.substr(dot) : path + suffix;
}

// The summary line's members (the trace's names), with the configuration first.
nlohmann::ordered_json run_json(const Config& c, const RunMetrics& m, const NodeNames& names) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(trace_summary(m));
  j.erase("type");
  j.erase("t");
  // Whose trip each row is: its source, destination and departure (node names as the
  // network file gives them, sim/node_names.h).
  if (j.contains("vehicles")) {
    for (size_t i = 0; i < j["vehicles"].size() && i < m.vehicles.size(); ++i) {
      const VehicleMetrics& v = m.vehicles[i];
      j["vehicles"][i]["source"] = names(v.source);
      j["vehicles"][i]["destination"] = names(v.destination);
      j["vehicles"][i]["depart_s"] = v.depart_s;
    }
  }
  nlohmann::ordered_json out;
  out["config"] = c.id;
  out["name"] = c.name;
  out["end_s"] = m.end_s;
  for (auto& [key, value] : j.items()) out[key] = value;
  return out;
}

void print_table(const std::vector<Config>& configs, const std::vector<RunMetrics>& runs) {
  std::printf("%-6s %-18s %9s %8s %8s %10s %8s %10s %8s %8s\n", "config", "name", "travel_s",
              "wait_s", "recalc", "encounters", "repeats", "backtracks", "success", "messages");
  for (size_t k = 0; k < configs.size(); ++k) {
    const RunMetrics& m = runs[k];
    std::printf("%-6d %-18s %9.2f %8.2f %8.2f %10.2f %8.2f %10.2f %7.1f%% %8d\n", configs[k].id,
                configs[k].name.c_str(), m.mean_travel_s, m.mean_wait_s, m.mean_recalculations,
                m.mean_encounters, m.mean_repeat_encounters, m.mean_backtracks,
                100.0 * m.success_rate, m.messages);
  }
}

// Every vehicle of every run as rows of the sweep's vehicles.csv (sim/sweep/records.h):
// `run` counts the configurations in the order they ran.
Status write_vehicle_rows(const std::string& path, const DrawnScenario& draw,
                          const std::vector<Config>& configs, const std::vector<RunMetrics>& runs) {
  std::string text = vehicles_csv_header();
  const NodeNames names(draw.network);
  for (size_t k = 0; k < configs.size(); ++k) {
    RunRecord r;
    r.run = static_cast<int64_t>(k);
    r.vehicles = draw.spec.vehicles;
    r.obstacles = draw.spec.obstacles;
    r.pattern = draw.spec.pattern;
    r.trial = draw.settings.trial;
    r.config = configs[k].id;
    append_vehicles_csv_rows(r, runs[k].vehicles, &text, &names);
  }
  return write_file(path, text);
}

// One traced run into `path`. With --trace-vehicles the whole trace goes to a temporary file
// beside it and is clipped to those vehicles (replay/clip.h: the header says which).
// TODO(issue 14 part two): filter in the writer, so a 100,000-vehicle run never writes the
// whole trace.
Status run_traced(Engine& engine, const DrawnScenario& draw, const Config& c,
                  const RunCommandOptions& o, const std::string& path, RunMetrics* metrics) {
  const bool clip = !o.trace_vehicles.empty();
  const std::string whole =
      clip ? temporary_path_for(path) + ".whole" +
                 (compression_for_path(path) == FileCompression::kGzip ? ".gz" : "")
           : path;
  TraceWriterOptions wopts;
  wopts.receive_events = !o.no_receive_events;
  TraceWriter writer(whole, wopts);
  Status s = writer.begin(draw.network, draw.scenario, c, draw.header_info(draw.settings.seed));
  if (s.ok()) {
    *metrics = engine.run(draw.scenario, c, &writer);
    s = writer.commit(*metrics);
  }
  if (!s.ok() || !clip) return s;
  ClipOptions options;
  options.vehicles = o.trace_vehicles;
  options.source = "run";  // no file: the run itself
  ClipResult result;
  s = clip_trace(whole, path, options, &result);
  discard_temporary(whole);
  return s;
}

}  // namespace

int run_command(const RunCommandOptions& o) {
  if (o.print_scenario) {
    ScenarioSettings settings;
    if (Status s = resolve_scenario(o.scenario, &settings); !s.ok())
      return report_failure("run", s);
    std::cout << scenario_json(settings) << "\n";
    return 0;
  }
  DrawnScenario draw;
  if (Status s = draw_scenario(o.scenario, &draw); !s.ok()) return report_failure("run", s);
  if (o.no_receive_events && !draw.settings.model.mechanisms.reports_reach_all()) {
    return report_failure(
        "run", Status::InvalidArgument(
                   "--no-receive-events: receive lines can be left out only when every report "
                   "reaches every vehicle (comm.* and trust.defence at their defaults, or "
                   "trust.defence plausibility): replay could not tell who heard what"));
  }
  const Network& network = draw.network;
  const ScenarioSpec& spec = draw.spec;
  const Scenario& scenario = draw.scenario;

  std::vector<Config> configs;
  if (o.config == "all") {
    for (int id = 1; id <= kConfigCount; ++id) configs.push_back(draw.config(id));
  } else {
    configs.push_back(draw.config(std::stoi(o.config)));
  }

  const int threads = threads_or_cores(o.threads);
  Engine engine(network, threads);
  std::vector<RunMetrics> runs;
  for (const Config& c : configs) {
    if (o.trace.empty()) {
      runs.push_back(engine.run(scenario, c));
      continue;
    }
    const std::string path = trace_path_for(o.trace, c.id, configs.size() > 1);
    RunMetrics metrics;
    if (Status s = run_traced(engine, draw, c, o, path, &metrics); !s.ok()) {
      return report_failure("run", s);
    }
    runs.push_back(metrics);
  }

  if (!o.csv.empty()) {
    if (Status s = write_vehicle_rows(o.csv, draw, configs, runs); !s.ok()) {
      return report_failure("run", s);
    }
  }
  if (o.json) {
    nlohmann::ordered_json out;
    out["network"] = {{"path", draw.network_path},
                      {"name", network.name()},
                      {"nodes", network.node_count()},
                      {"arcs", network.arc_count()}};
    out["seed"] = draw.settings.seed;
    out["scenario"] = nlohmann::ordered_json::parse(trace_scenario(draw.draw()));
    out["runs"] = nlohmann::ordered_json::array();
    const NodeNames names(network);
    for (size_t k = 0; k < configs.size(); ++k)
      out["runs"].push_back(run_json(configs[k], runs[k], names));
    std::cout << json_text(out, 2) << "\n";
  } else {
    std::printf(
        "network %s (%d nodes, %d arcs), %d vehicles, %d obstacles, %s, seed %llu, trial %d\n\n",
        network.name().c_str(), network.node_count(), network.arc_count(), spec.vehicles,
        spec.obstacles, pattern_name(spec.pattern),
        static_cast<unsigned long long>(draw.settings.seed), draw.settings.trial);
    print_table(configs, runs);
  }
  return 0;
}

}  // namespace loopscope

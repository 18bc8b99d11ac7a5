#include "cli/scenario_options.h"

#include <iostream>

#include "cli/assets.h"
#include "cli/command_line.h"
#include "cli/seed_option.h"
#include "sim/base/input_limits.h"
#include "sim/io/network_files.h"

namespace loopscope {

namespace {

// Marks `name` as given on the command line when the option is parsed.
CLI::Option* noted(CLI::Option* option, ScenarioOptions* o, const char* name) {
  return option->each([o, name](const std::string&) { o->given.insert(name); });
}

}  // namespace

void add_scenario_options(CLI::App* cmd, ScenarioOptions* o) {
  noted(
      cmd->add_option("--network", o->network,
                      "Network file (GraphML, JSON or TNTP X_net.tntp); default: shipped paper86"),
      o, "network");
  noted(cmd->add_option("--vehicles", o->vehicles, "Number of vehicles (default 55)")
            ->check(number_range(1, limits::kMaxVehicles)),
        o, "vehicles");
  noted(cmd->add_option("--obstacles", o->obstacles, "Number of obstacle nodes (default 20)")
            ->check(number_range(0, limits::kMaxObstacles)),
        o, "obstacles");
  noted(
      cmd->add_option("--pattern", o->pattern,
                      "Trip pattern: left-right (default), random, or od (a TNTP set's trip table)")
          ->check(CLI::IsMember({"left-right", "random", "od"})),
      o, "pattern");
  noted(cmd->add_option("--seed", o->seed, "Master seed (default 1)")->check(seed_validator()), o,
        "seed");
  noted(cmd->add_option("--trial", o->trial, "Trial index of the cell (default 0)")
            ->check(number_range(0, 1000000000)),
        o, "trial");
  add_network_load_flags(cmd, &o->load);
}

void add_scenario_file_options(CLI::App* cmd, ScenarioOptions* o) {
  cmd->add_option("--scenario", o->scenario_file,
                  "Scenario file (docs/scenario.md); the flags above and --set override it");
  cmd->add_option("--set", o->sets,
                  "Set one scenario key, e.g. --set memory.policy=expiry (repeatable, applied "
                  "in order, last)")
      ->allow_extra_args(false);
  noted(cmd->add_option("--horizon", o->horizon_s, "Horizon in seconds (default 300)")
            ->check(number_range(1e-9, limits::kMaxSeconds)),
        o, "horizon");
}

Status resolve_scenario(const ScenarioOptions& o, ScenarioSettings* out) {
  ScenarioSettings s;
  if (!o.scenario_file.empty()) {
    if (Status st = load_scenario_file(o.scenario_file, &s); !st.ok()) return st;
  }
  const auto given = [&](const char* name) { return o.given.count(name) > 0; };
  if (given("network")) s.network = o.network;
  if (given("vehicles")) s.spec.vehicles = o.vehicles;
  if (given("obstacles")) s.spec.obstacles = o.obstacles;
  if (given("pattern") && !parse_pattern(o.pattern, &s.spec.pattern)) {
    return Status::InvalidArgument("--pattern must be left-right, random or od");
  }
  if (given("seed")) s.seed = o.seed;
  if (given("trial")) s.trial = o.trial;
  if (given("horizon")) s.model.horizon_s = o.horizon_s;
  for (const std::string& assignment : o.sets) {
    if (Status st = apply_scenario_assignment(&s, assignment); !st.ok()) {
      return st.prefixed("--set " + assignment + ": ");
    }
  }
  if (Status st = check_scenario(s); !st.ok()) return st;
  *out = std::move(s);
  return Status::Ok();
}

TraceHeaderInfo DrawnScenario::header_info(uint64_t master_seed) const {
  TraceHeaderInfo info;
  info.seed = master_seed;
  info.scenario = draw();
  info.settings = settings;
  return info;
}

Status draw_scenario(const ScenarioOptions& o, DrawnScenario* out) {
  if (Status s = resolve_scenario(o, &out->settings); !s.ok()) return s;
  const ScenarioSettings& settings = out->settings;
  out->network_path = settings.network.empty() ? default_network_path() : settings.network;
  NetworkLoadOptions load;
  if (Status s = network_load_options(o.load, &load); !s.ok()) return s;
  if (Status s = load_network(out->network_path, &out->network, load); !s.ok()) return s;
  out->spec = settings.spec;
  out->trial = settings.trial;
  out->cell_seed = cell_seed(settings.seed, out->spec, settings.trial);
  return generate_scenario(out->network, out->spec, out->cell_seed, &out->scenario)
      .prefixed(out->network_path + ": ");
}

}  // namespace loopscope

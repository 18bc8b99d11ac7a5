#include "cli/scenario_options.h"

#include <iostream>

#include "cli/assets.h"
#include "cli/seed_option.h"
#include "sim/base/input_limits.h"
#include "sim/io/network_files.h"

namespace loopscope {

void add_scenario_options(CLI::App* cmd, ScenarioOptions* o) {
  cmd->add_option("--network", o->network,
                  "Network file (GraphML, JSON or TNTP X_net.tntp); default: shipped paper86");
  cmd->add_option("--vehicles", o->vehicles, "Number of vehicles (default 55)")
      ->check(CLI::Range(1, limits::kMaxVehicles));
  cmd->add_option("--obstacles", o->obstacles, "Number of obstacle nodes (default 20)")
      ->check(CLI::Range(0, limits::kMaxObstacles));
  cmd->add_option("--pattern", o->pattern, "Trip pattern (default left-right)")
      ->check(CLI::IsMember({"left-right", "random"}));
  cmd->add_option("--seed", o->seed, "Master seed (default 1)")->check(seed_validator());
  cmd->add_option("--trial", o->trial, "Trial index of the cell (default 0)")
      ->check(CLI::Range(0, 1000000000));
  add_network_load_flags(cmd, &o->load);
}

TraceHeaderInfo DrawnScenario::header_info(uint64_t master_seed) const {
  TraceHeaderInfo info;
  info.seed = master_seed;
  info.scenario = draw();
  return info;
}

Status draw_scenario(const ScenarioOptions& o, DrawnScenario* out) {
  out->network_path = o.network.empty() ? default_network_path() : o.network;
  NetworkLoadOptions load;
  if (Status s = network_load_options(o.load, &load); !s.ok()) return s;
  if (Status s = load_network(out->network_path, &out->network, load); !s.ok()) return s;
  out->spec = ScenarioSpec{};
  out->spec.vehicles = o.vehicles;
  out->spec.obstacles = o.obstacles;
  if (!parse_pattern(o.pattern, &out->spec.pattern)) {
    return Status::InvalidArgument("--pattern must be left-right or random");
  }
  out->trial = o.trial;
  out->cell_seed = cell_seed(o.seed, out->spec, o.trial);
  return generate_scenario(out->network, out->spec, out->cell_seed, &out->scenario)
      .prefixed(out->network_path + ": ");
}

}  // namespace loopscope

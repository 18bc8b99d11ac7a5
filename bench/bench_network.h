#pragma once
// The network every benchmark measures on: the shipped default (assets/networks), or the
// generator's identical output if the asset cannot be read; the city-sized grids; and the
// trace the rendering benchmarks draw.

#include <string>

#include "sim/config.h"
#include "sim/engine.h"
#include "sim/io/grid_generator.h"
#include "sim/io/network_files.h"
#include "sim/io/network_generator.h"
#include "sim/io/trace_writer.h"
#include "sim/scenario.h"

namespace loopscope {

inline const Network& bench_default_network() {
  static const Network network = [] {
    Network g;
    const std::string path = std::string(LOOPSCOPE_ASSET_DIR) + "/networks/paper86.graphml";
    if (!load_network(path, &g).ok()) g = generate_network();
    return g;
  }();
  return network;
}

// A generated columns x rows grid, seeded as `loopscope network generate --grid WxH` seeds it
// by default, so that the command's file is this network and `run` on it repeats a
// benchmark's runs.
inline Network bench_grid_network(int columns, int rows) {
  GridGeneratorOptions grid;
  grid.columns = columns;
  grid.rows = rows;
  grid.seed = NetworkGeneratorOptions().seed;
  return generate_grid_network(grid);
}

// `spec`'s draw on `network` (cell seed of master seed 1, trial 0) under Config `config_id`,
// written as a trace to `path`.
inline Status write_bench_trace(const std::string& path, const Network& network,
                                const ScenarioSpec& spec, int config_id) {
  Scenario scenario;
  if (Status s = generate_scenario(network, spec, cell_seed(1, spec, 0), &scenario); !s.ok())
    return s;
  const Config config = config_by_id(config_id);
  TraceWriter writer(path);
  TraceHeaderInfo info;
  info.seed = 1;
  if (Status s = writer.begin(network, scenario, config, info); !s.ok()) return s;
  Engine engine(network);
  const RunMetrics m = engine.run(scenario, config, &writer);
  return writer.commit(m);
}

// The default scenario (55 vehicles, 20 obstacles, left-right, seed 1) under Config 4, the
// looping configuration, written as a trace to `path`.
inline Status write_bench_trace(const std::string& path) {
  return write_bench_trace(path, bench_default_network(), ScenarioSpec{}, 4);
}

}  // namespace loopscope

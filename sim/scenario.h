#pragma once
// What one run is played on: the vehicles' trips and the obstacle windows.
// Drawn once per (vehicles, obstacles, pattern, trial) cell, and shared by all six
// configurations of that cell (common random numbers, docs/model.md, "Experiments").

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "sim/base/status.h"
#include "sim/network.h"

namespace loopscope {

struct VehicleSpec {
  int source = 0;
  int destination = 0;
  double depart_s = 0.0;
};

struct ObstacleSpec {
  int node = 0;
  double appear_s = 0.0;
  double clear_s = std::numeric_limits<double>::infinity();  // inf: the whole run
};

struct Scenario {
  std::vector<VehicleSpec> vehicles;
  std::vector<ObstacleSpec> obstacles;
};

enum class Pattern { kLeftRight, kRandom };

const char* pattern_name(Pattern p);  // "left-right" / "random"
bool parse_pattern(const std::string& text, Pattern* out);

struct ScenarioSpec {
  int vehicles = 55;
  int obstacles = 20;
  Pattern pattern = Pattern::kLeftRight;
  double max_depart_s = 10.0;  // departures uniform in [0, max_depart_s]
};

// The seed of one cell, derived from the master seed and the cell's coordinates.
uint64_t cell_seed(uint64_t master_seed, const ScenarioSpec& spec, int trial);

// Draws the vehicles, then the obstacles from nodes that are no vehicle's source or
// destination. Every destination is reachable from its source. Refuses (with a message
// saying why) a spec that cannot be drawn: too few boundary nodes, too few free nodes.
Status generate_scenario(const Network& network, const ScenarioSpec& spec, uint64_t seed,
                         Scenario* out);

// The nodes the left-right pattern draws from: within 5% of the width of min / max x.
std::vector<int> west_nodes(const Network& network);
std::vector<int> east_nodes(const Network& network);

}  // namespace loopscope

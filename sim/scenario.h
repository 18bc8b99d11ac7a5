#pragma once
// What one run is played on: the vehicles' trips and the obstacle windows.
// Drawn once per (vehicles, obstacles, pattern, trial) cell, and shared by all six
// configurations of that cell (common random numbers, docs/model.md, "Experiments").
// What the paper does not draw (random obstacle windows, partial obstacles, who adopts,
// who attacks) comes from streams of its own, so with the defaults the draw is the paper's
// bit for bit, and changing one of them never moves another (docs/model.md, "Beyond the
// paper").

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
  int config = 0;         // 0: the run's configuration; 2..6: this one (mixed adoption)
  bool attacker = false;  // sends the false reports listed in Scenario::false_reports
};

struct ObstacleSpec {
  int node = 0;
  double appear_s = 0.0;
  double clear_s = std::numeric_limits<double>::infinity();  // inf: the whole run
  double severity = 1.0;  // 1: blocks; below 1: holds a vehicle severity * clearance_s
};

// A report of an obstacle that is not there, sent by an attacker at `t`.
struct FalseReport {
  int vehicle = 0;
  int node = 0;
  double t = 0.0;
  bool operator==(const FalseReport&) const = default;
};

struct Scenario {
  std::vector<VehicleSpec> vehicles;
  std::vector<ObstacleSpec> obstacles;
  std::vector<FalseReport> false_reports;  // in time order (ties: attacker, then draw order)
  uint64_t channel_seed = 0;               // which messages a lossy channel drops
};

// left-right: the paper's west-to-east trips; random: any two nodes with a route between them;
// od: pairs drawn from the network's demand table in proportion to its flows (sim/od_demand.h).
enum class Pattern { kLeftRight, kRandom, kOd };

const char* pattern_name(Pattern p);  // "left-right" / "random" / "od"
bool parse_pattern(const std::string& text, Pattern* out);

// When obstacle windows open and how long they last. The default is the paper's: open
// from 0 s for the whole run.
enum class WindowDuration : uint8_t { kWholeRun, kFixed, kUniform, kExponential };
const char* window_duration_name(WindowDuration d);  // "whole-run", "fixed", ...
bool parse_window_duration(const std::string& text, WindowDuration* out);

struct ObstacleWindowSpec {
  double appear_min_s = 0.0;  // opens uniformly in [appear_min_s, appear_max_s]
  double appear_max_s = 0.0;
  WindowDuration duration = WindowDuration::kWholeRun;
  double duration_s = 60.0;      // kFixed: the duration; kExponential: the mean
  double duration_min_s = 30.0;  // kUniform
  double duration_max_s = 90.0;

  bool paper() const { return *this == ObstacleWindowSpec{}; }
  bool operator==(const ObstacleWindowSpec&) const = default;
};

struct ScenarioSpec {
  int vehicles = 55;
  int obstacles = 20;
  Pattern pattern = Pattern::kLeftRight;
  double max_depart_s = 10.0;       // departures uniform in [0, max_depart_s]
  double boundary_fraction = 0.05;  // left-right: the west/east bands, of the width
  ObstacleWindowSpec windows;
  double partial_fraction = 0.0;  // obstacles of severity `severity` (a coupled draw)
  double severity = 0.5;
  double adoption = 1.0;          // vehicles running the chosen configuration
  int fallback_config = 2;        // what the others run (2..6)
  double attackers = 0.0;         // vehicles sending false reports
  int false_reports = 1;          // reports per attacker
  double report_window_s = 30.0;  // their times: uniform in [0, report_window_s]

  bool operator==(const ScenarioSpec&) const = default;
};

// The seed of one cell, derived from the master seed and the cell's coordinates.
uint64_t cell_seed(uint64_t master_seed, const ScenarioSpec& spec, int trial);

// Draws the vehicles, then the obstacles from nodes that are no vehicle's source or
// destination. Every destination is reachable from its source. Refuses (with a message
// saying why) a spec that cannot be drawn: too few boundary nodes, too few free nodes.
Status generate_scenario(const Network& network, const ScenarioSpec& spec, uint64_t seed,
                         Scenario* out);

// The nodes the left-right pattern draws from: within `fraction` (5%) of the width of
// min / max x.
std::vector<int> west_nodes(const Network& network, double fraction = 0.05);
std::vector<int> east_nodes(const Network& network, double fraction = 0.05);

}  // namespace loopscope

#pragma once
// The six coordination configurations of the paper as three switches (docs/model.md, "The six
// configurations").

#include <string>

#include "sim/mechanisms.h"

namespace loopscope {

struct Config {
  int id = 2;
  std::string name = "no-reroute";
  bool obstacles = true;      // false only in Config 1: the draw's obstacles are removed
  bool comm = false;          // send and receive obstacle broadcasts
  bool memory = false;        // OMM: keep the known-obstacle set O_i for the whole trip
  bool self_reroute = false;  // the reroute_after_s trigger with backtrack
  double clearance_s = 10.0;
  double reroute_after_s = 8.0;
  double horizon_s = 300.0;
  Mechanisms mechanisms;  // the rules beyond the paper; the defaults are the paper's
};

constexpr int kConfigCount = 6;

// Config 1..6 with the paper's defaults. REQUIRES: 1 <= id <= 6.
Config config_by_id(int id);

// The switches of configuration `id` (comm, memory, self_reroute, obstacles) with every model
// parameter and mechanism of `model`: what a vehicle of another configuration plays in a
// run of `model` (docs/model.md, "Mixed adoption"). REQUIRES: 1 <= id <= 6.
Config config_like(int id, const Config& model);

}  // namespace loopscope

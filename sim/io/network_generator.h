#pragma once
// The seeded generator of the default network (docs/model.md, "Network"): the paper's 86
// intersections and 161 two-way segments, with west and east boundary columns and an
// obstacle-free left-to-right trip of about 22.5 s. Same options, same network, bit for bit,
// on any machine.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/base/status.h"
#include "sim/network.h"

namespace loopscope {

struct NetworkGeneratorOptions {
  uint64_t seed = 86161;       // the default network's seed
  int columns = 10, rows = 9;  // base grid
  int target_nodes = 86, target_segments = 161;
  double spacing_m = 40.0;            // base grid spacing
  double target_left_right_s = 22.5;  // mean free-flow west->east trip, seconds
};

// Whether generate_network can meet the options: the message says which target is out of
// reach of the grid.
Status check_generator_options(const NetworkGeneratorOptions& options);

// Nodes are "n0", "n1", ... in column-major order of the base grid (west column first, south
// to north within a column), removed grid points skipped; arcs are the segments in order of
// (lower node index, higher node index), each as its forward then its reverse arc.
// REQUIRES: check_generator_options(options).ok(); throws std::invalid_argument otherwise.
Network generate_network(const NetworkGeneratorOptions& options = {});

// The generated network's name: "paper86" for the default options only (the shipped
// network); otherwise "generated<nodes>-seed<seed>", so another seed's network is never
// taken for the paper's.
std::string generated_network_name(const NetworkGeneratorOptions& options);

// The boundary columns of the left-right pattern (docs/model.md): the nodes whose x lies within 5%
// of the network's width from its least (west) or greatest (east) x, in index order.
std::vector<int> west_boundary(const Network& network);
std::vector<int> east_boundary(const Network& network);

}  // namespace loopscope

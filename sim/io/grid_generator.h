#pragma once
// City-sized synthetic networks (`loopscope network generate --grid WxH`): a jittered grid of
// streets with faster arterials, for benchmarks and scale tests where no real city is at hand.
// Seeded: same options, same network, bit for bit, on any machine (every draw from Rng, no
// std distribution, -ffp-contract=off).
//
//   columns x rows intersections, spacing_m apart, each moved by up to 15% of the spacing in
//   x and y; every grid segment a two-way street (two arcs of one travel time); every 8th
//   row and column an arterial at 60 km/h, the others local streets at 30 km/h, each
//   segment's speed within +-15% of its class's (so no two routes tie); travel time =
//   Euclidean length / speed. Node "c<column>r<row>", column-major (west column first, south
//   to north), arcs by (lower node, higher node), forward then reverse. Strongly connected.

#include <cstdint>

#include "sim/base/status.h"
#include "sim/network.h"

namespace loopscope {

struct GridGeneratorOptions {
  int columns = 10, rows = 10;
  uint64_t seed = 1;
  double spacing_m = 100.0;
};

// InvalidArgument when the grid is smaller than 2 x 2 or has more nodes or arcs than the
// network limits allow (sim/base/input_limits.h).
Status check_grid_options(const GridGeneratorOptions& options);

// REQUIRES: check_grid_options(options).ok(). Named "grid<W>x<H>".
Network generate_grid_network(const GridGeneratorOptions& options);

// "320x320" -> 320, 320; false when the text is not two positive integers joined by 'x'.
bool parse_grid_size(const std::string& text, int* columns, int* rows);

}  // namespace loopscope

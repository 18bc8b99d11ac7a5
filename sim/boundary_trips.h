#pragma once
// Free-flow times between the west and east boundaries of a network (`network info`, the
// left-right pattern of docs/model.md): one shortest-path search per node of the smaller
// boundary, not one per pair, over worker threads, so a city network answers in a second or
// two.

#include <vector>

#include "sim/network.h"

namespace loopscope {

struct BoundaryTrips {
  int pairs = 0;                            // (west, east) pairs with a route, west != east
  int unreachable = 0;                      // pairs without one
  double min_s = 0, mean_s = 0, max_s = 0;  // over the pairs with a route; 0 when none
};

// The same figures whatever `threads` is: each search's times are kept and summed in
// (west, east) order afterwards. Searches go forward from the west nodes unless the east
// boundary is smaller (then backward from the east nodes, which may differ in the last bit
// of a time from the forward sum).
BoundaryTrips boundary_trips(const Network& network, const std::vector<int>& west,
                             const std::vector<int>& east, int threads);

}  // namespace loopscope

#pragma once
// Strongly connected components: which nodes can all reach each other. Real road networks
// are not always strongly connected (a one-way street out of the extract, a car park with
// one gate); trips are drawn inside the largest component (docs/model.md, "Network").

#include <vector>

#include "sim/network.h"

namespace loopscope {

struct Components {
  std::vector<int> of_node;  // component index of each node
  std::vector<int> sizes;    // nodes in each component
  int largest = -1;          // the largest component (the lowest index among equal ones)
  int count() const { return static_cast<int>(sizes.size()); }
};

// Tarjan's algorithm, iterative (no recursion depth limit): O(nodes + arcs). Components are
// numbered in the order Tarjan's algorithm closes them, from node 0 on, so the numbering is
// a function of the network.
Components strongly_connected_components(const Network& network);

// The nodes of the largest strongly connected component, ascending.
std::vector<int> largest_component_nodes(const Network& network);

// Which nodes trips are drawn between (1 by node): any one reaches any other by a route that
// passes no no-through node (sim/network.h). Without no-through nodes these are the largest
// strongly connected component's. With them, the largest component of the through nodes
// (arcs between two of them only), and each no-through node with an arc into that component
// and an arc from it: the rule is sufficient, so a zone joined only by other zones is left
// out (docs/model.md, "Network").
std::vector<char> trip_endpoint_flags(const Network& network);

}  // namespace loopscope

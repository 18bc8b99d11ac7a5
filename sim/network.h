#pragma once
// The road network: a directed graph stored as CSR arrays (RoutingKit style).
// Nodes carry x/y in metres; arcs carry a constant travel time in seconds.
// A two-way road segment is two arcs.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sim/base/status.h"

namespace loopscope {

struct Node {
  std::string id;  // the id in the source file (GraphML node id, JSON id)
  double x = 0.0;  // metres
  double y = 0.0;  // metres
};

struct Arc {
  int from = 0;
  int to = 0;
  double travel_s = 0.0;  // > 0
};

class Network {
 public:
  Network() = default;
  // Builds the CSR index. Arcs keep their given order within each tail node.
  // REQUIRES: every arc's endpoints index into nodes (check_network says why not).
  Network(std::string name, std::vector<Node> nodes, std::vector<Arc> arcs);

  const std::string& name() const { return name_; }
  int node_count() const { return static_cast<int>(nodes_.size()); }
  int arc_count() const { return static_cast<int>(arcs_.size()); }
  const std::vector<Node>& nodes() const { return nodes_; }
  const Node& node(int v) const { return nodes_[v]; }
  // Arcs in input order (the order written to traces and files).
  const std::vector<Arc>& arcs() const { return arcs_; }

  // CSR view: out-arcs of u are [first_out(u), first_out(u+1)) in head()/travel().
  int first_out(int u) const { return first_out_[u]; }
  int head(int a) const { return head_[a]; }
  double travel(int a) const { return travel_[a]; }

  // Travel time of the fastest arc u->v, or a negative value when there is none.
  double arc_travel_s(int u, int v) const;
  // Euclidean distance between two nodes' coordinates, in metres.
  double distance_m(int u, int v) const;
  // Number of two-way segments: unordered pairs {u,v} with arcs both ways.
  int two_way_segment_count() const;
  // Network extent (for boundary columns and drawing).
  double min_x() const { return min_x_; }
  double max_x() const { return max_x_; }
  double min_y() const { return min_y_; }
  double max_y() const { return max_y_; }

 private:
  std::string name_;
  std::vector<Node> nodes_;
  std::vector<Arc> arcs_;
  std::vector<int> first_out_;  // node_count + 1
  std::vector<int> head_;
  std::vector<double> travel_;
  double min_x_ = 0, max_x_ = 0, min_y_ = 0, max_y_ = 0;
};

// Checks what a loader must refuse: empty graph, an arc endpoint out of range, a
// travel time that is not finite and > 0, non-finite coordinates, duplicate node ids.
// The message names the offending node or arc by index and id; `where` (a file name)
// starts it when given.
Status check_network(const std::vector<Node>& nodes, const std::vector<Arc>& arcs,
                     const std::string& where = "");

// Whether `to` can be reached from `from` along arcs.
bool reachable(const Network& network, int from, int to);
// Whether every node reaches every other (strongly connected).
bool strongly_connected(const Network& network);

}  // namespace loopscope

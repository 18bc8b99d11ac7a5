#pragma once
// The road network: a directed graph stored as CSR arrays (RoutingKit style).
// Nodes carry x/y in metres; arcs carry a constant travel time in seconds.
// A two-way road segment is two arcs.
//
// Optional, for real road networks (docs/model.md, "Network"): an arc's shape (the points a
// curved road passes between its ends, for drawing and for its length), nodes that traffic
// may end at but never pass through (TNTP zone centroids), and the projection the
// coordinates were brought into metres with.

#include <cstdint>
#include <span>
#include <string>
#include <utility>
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

// A point of an arc's shape, in metres.
struct ShapePoint {
  double x = 0.0, y = 0.0;
  bool operator==(const ShapePoint&) const = default;
};

// One origin-destination pair of a demand table by node index, and its weight (a TNTP trip
// table's flow): what the od pattern draws trips from (sim/od_demand.h).
struct OdWeight {
  int source = 0;
  int destination = 0;
  double flow = 0.0;  // > 0
  bool operator==(const OdWeight&) const = default;
};

// How geographic coordinates were projected to metres (both empty: they were given in metres).
struct NetworkProjection {
  std::string from;  // the file's crs, as written ("epsg:4326")
  std::string to;    // the projected CRS the coordinates are in ("EPSG:32632")
  bool empty() const { return from.empty() && to.empty(); }
  bool operator==(const NetworkProjection&) const = default;
};

// What a network may carry besides nodes and arcs. Every member may be empty.
struct NetworkExtras {
  // By arc (input order), empty or one list per arc: the points between the arc's ends; an
  // empty list is a straight arc.
  std::vector<std::vector<ShapePoint>> arc_via;
  // By arc, empty or one per arc: the road's length in metres when the file gives it (TNTP),
  // which then counts instead of the shape's or the Euclidean one. >= 0.
  std::vector<double> arc_length_m;
  // By node, empty or one flag per node: 1 = no through traffic (a route may start or end
  // there, never pass it).
  std::vector<char> no_through;
  NetworkProjection projection;
  // The demand read with the network (a TNTP set's X_trips.tntp), in file order; empty when
  // there is none.
  std::vector<OdWeight> demand;
};

class Network {
 public:
  Network() = default;
  // Builds the CSR index. Arcs keep their given order within each tail node.
  // REQUIRES: every arc's endpoints index into nodes (check_network says why not).
  Network(std::string name, std::vector<Node> nodes, std::vector<Arc> arcs,
          NetworkExtras extras = {});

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
  // The length of the road from u to v, in metres: the fastest arc u->v's (else the fastest
  // v->u's, the way a backtrack goes), which is its shape's length when it has one and
  // otherwise, as for a pair with no arc, the Euclidean distance between the two nodes.
  double distance_m(int u, int v) const;
  // An arc's length (input order): the one the file gave, else its shape's, else Euclidean
  // between its ends.
  double arc_length_m(int arc) const;

  // Optional data (NetworkExtras); empty spans and lists when the network has none.
  bool has_shapes() const { return !extras_.arc_via.empty(); }
  // Whether arcs have lengths of their own (shapes or given lengths).
  bool has_arc_lengths() const { return has_shapes() || !extras_.arc_length_m.empty(); }
  // The points between arc `arc`'s ends (input order); empty for a straight arc.
  std::span<const ShapePoint> arc_via(int arc) const;
  bool has_no_through() const { return !extras_.no_through.empty(); }
  // Whether routes may not pass node v (they may start or end there).
  bool no_through(int v) const { return !extras_.no_through.empty() && extras_.no_through[v]; }
  // The flags by node, for the router: empty when every node may be passed.
  const std::vector<char>& no_through_flags() const { return extras_.no_through; }
  const NetworkProjection& projection() const { return extras_.projection; }
  // The origin-destination flows read with the network (NetworkExtras::demand).
  const std::vector<OdWeight>& demand() const { return extras_.demand; }
  // Attaches a demand table read after the network (its pairs index into this network:
  // check_network_extras says what is refused).
  void set_demand(std::vector<OdWeight> demand) { extras_.demand = std::move(demand); }
  const NetworkExtras& extras() const { return extras_; }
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
  std::vector<int> arc_of_slot_;  // CSR slot -> input arc, only when arcs have lengths
  NetworkExtras extras_;
  double min_x_ = 0, max_x_ = 0, min_y_ = 0, max_y_ = 0;
};

// Checks what a loader must refuse: empty graph, an arc endpoint out of range, a
// travel time that is not finite and > 0, non-finite coordinates, duplicate node ids.
// The message names the offending node or arc by index and id; `where` (a file name)
// starts it when given.
Status check_network(const std::vector<Node>& nodes, const std::vector<Arc>& arcs,
                     const std::string& where = "");
// The same for the extras: list sizes (one per arc, one per node, or none) and finite shape
// points within the coordinate limit.
Status check_network_extras(const NetworkExtras& extras, size_t node_count, size_t arc_count,
                            const std::string& where = "");

// Whether `to` can be reached from `from` along arcs.
bool reachable(const Network& network, int from, int to);
// Whether every node reaches every other (strongly connected).
bool strongly_connected(const Network& network);

}  // namespace loopscope

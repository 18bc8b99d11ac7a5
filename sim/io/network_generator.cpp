// How the default network is made (the paper shows its 86-node, 161-segment network only
// as a picture, so we build one with the same counts and the same west/east structure):
//
// 1. Base grid. columns x rows points (10 x 9 = 90) at `spacing_m`, with continuous jitter:
//    x by at most 10% of the spacing (and at most 2% of the width), y by at most 20%. The x
//    bound keeps the first and last columns inside the 5%-of-width boundary bands of the
//    left-right pattern and the second and second-to-last columns outside them (true for up
//    to 16 columns), so each boundary is exactly one grid column.
// 2. Removal. columns*rows - target_nodes interior points (never in the first or last column,
//    never in the first or last row) go, drawn in a seeded order and kept at least two
//    apart in both x and y, so no two share a segment or a cell: each costs exactly 4 grid
//    segments and 4 cells, and the ring of 8 around it keeps the graph connected. Greedy
//    drawing always succeeds because the limit in check_generator_options is a quarter of
//    the densest such packing.
// 3. Diagonals. The grid now has C(R-1) + R(C-1) - 4*removed segments (145 by default);
//    the missing ones up to target_segments (16) are diagonals of distinct cells with all
//    four corners present, cells and directions drawn from the seed. Jittered cells stay
//    convex, so a diagonal never crosses another segment.
// 4. Travel times. Each two-way segment is two arcs of one travel time, length / speed, the
//    speed drawn uniformly within +-20% of 50 km/h, so that no two routes tie. All times are
//    then scaled by one factor so that the mean free-flow shortest time over all (west node,
//    east node) pairs is target_left_right_s.
//
// Node indices are column-major grid order with removed points skipped (n0..n8 is the west
// column by default); segments are sorted by (lower node, higher node).
//
// Bit-identical output: every draw comes from Rng (no std distributions), each step from its
// own derived stream, in loops over vectors in index order; lengths use std::sqrt, which
// IEEE 754 rounds correctly (std::hypot is not required to), and the build has
// -ffp-contract=off.

#include "sim/io/network_generator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "sim/rng.h"
#include "sim/shortest_times.h"

namespace loopscope {

namespace {

constexpr double kFreeFlowSpeedMps = 50.0 / 3.6;
constexpr double kSpeedNoise = 0.2;
constexpr double kXJitterOfSpacing = 0.1;
constexpr double kXJitterOfWidth = 0.02;
constexpr double kYJitterOfSpacing = 0.2;
constexpr double kBoundaryFraction = 0.05;  // docs/model.md, Vehicles: the left-right pattern
constexpr int kMaxColumns = 16;             // beyond this the 5% band spans two columns

// One stream per step, so changing how much one step draws leaves the others unchanged.
enum Stream : uint64_t {
  kJitterStream = 1,
  kRemovalStream = 2,
  kDiagonalStream = 3,
  kSpeedStream = 4
};

struct Shape {
  int removed = 0;
  int grid_segments = 0;  // after removal
  int complete_cells = 0;
  int diagonals = 0;
  int max_removed = 0;
};

Shape shape_of(const NetworkGeneratorOptions& o) {
  Shape s;
  const int c = o.columns, r = o.rows;
  s.removed = c * r - o.target_nodes;
  s.grid_segments = c * (r - 1) + r * (c - 1) - 4 * s.removed;
  s.complete_cells = (c - 1) * (r - 1) - 4 * s.removed;
  s.diagonals = o.target_segments - s.grid_segments;
  // Points two apart on the interior's even sub-lattice are the densest packing; any
  // maximal set covers each of them with its 3x3 neighbourhood, which holds at most 4.
  const int packing = ((c - 2 + 1) / 2) * ((r - 2 + 1) / 2);
  s.max_removed = (packing + 3) / 4;
  return s;
}

template <typename T>
void shuffle(std::vector<T>& v, Rng& rng) {
  for (int i = static_cast<int>(v.size()) - 1; i > 0; --i) {
    std::swap(v[i], v[rng.uniform_int(0, i)]);
  }
}

double mean_left_right_s(const Network& g) {
  const std::vector<int> east = east_boundary(g);
  double sum = 0.0;
  int pairs = 0;
  const ForwardArcs arcs = forward_arcs(g);
  ShortestTimes search(g.node_count());
  for (int w : west_boundary(g)) {
    search.run(arcs.view(), w, g.no_through_flags());
    for (int e : east) {
      sum += search.time(e);
      ++pairs;
    }
  }
  return sum / pairs;
}

std::vector<int> boundary(const Network& g, bool west) {
  const double band = kBoundaryFraction * (g.max_x() - g.min_x());
  std::vector<int> nodes;
  for (int v = 0; v < g.node_count(); ++v) {
    const double x = g.node(v).x;
    if (west ? x - g.min_x() <= band : g.max_x() - x <= band) nodes.push_back(v);
  }
  return nodes;
}

}  // namespace

std::vector<int> west_boundary(const Network& network) { return boundary(network, true); }
std::vector<int> east_boundary(const Network& network) { return boundary(network, false); }

Status check_generator_options(const NetworkGeneratorOptions& o) {
  if (o.columns < 3 || o.columns > kMaxColumns || o.rows < 3) {
    return Status::InvalidArgument(
        "network generator: the grid needs 3 to " + std::to_string(kMaxColumns) +
        " columns and at least 3 rows (got " + std::to_string(o.columns) + " x " +
        std::to_string(o.rows) + ")");
  }
  if (!std::isfinite(o.spacing_m) || !(o.spacing_m > 0)) {
    return Status::InvalidArgument("network generator: spacing_m must be a finite number > 0");
  }
  if (!std::isfinite(o.target_left_right_s) || !(o.target_left_right_s > 0)) {
    return Status::InvalidArgument(
        "network generator: target_left_right_s must be a finite number > 0");
  }
  const Shape s = shape_of(o);
  if (s.removed < 0 || s.removed > s.max_removed) {
    return Status::InvalidArgument(
        "network generator: target_nodes " + std::to_string(o.target_nodes) + " needs " +
        std::to_string(s.removed) + " grid points removed; a " + std::to_string(o.columns) + " x " +
        std::to_string(o.rows) + " grid allows 0 to " + std::to_string(s.max_removed));
  }
  if (s.diagonals < 0 || s.diagonals > s.complete_cells) {
    return Status::InvalidArgument(
        "network generator: target_segments " + std::to_string(o.target_segments) +
        " is out of reach: the grid has " + std::to_string(s.grid_segments) +
        " segments and room for " + std::to_string(s.complete_cells) + " diagonals");
  }
  return Status::Ok();
}

namespace {

// The grid, column-major: point (c, r) is c * rows + r.
struct Grid {
  int cols = 0, rows = 0;
  int at(int c, int r) const { return c * rows + r; }
  int size() const { return cols * rows; }
};

// Step 1. Every grid point draws its jitter, removed or not, so the removal draw cannot
// shift the positions of the points that stay.
void jitter_points(const NetworkGeneratorOptions& o, const Grid& grid, std::vector<double>* gx,
                   std::vector<double>* gy) {
  const double width = (grid.cols - 1) * o.spacing_m;
  const double jx = std::min(kXJitterOfSpacing * o.spacing_m, kXJitterOfWidth * width);
  const double jy = kYJitterOfSpacing * o.spacing_m;
  Rng jitter(derive_seed(o.seed, {kJitterStream}));
  gx->assign(grid.size(), 0.0);
  gy->assign(grid.size(), 0.0);
  for (int c = 0; c < grid.cols; ++c) {
    for (int r = 0; r < grid.rows; ++r) {
      (*gx)[grid.at(c, r)] = c * o.spacing_m + jitter.uniform(-jx, jx);
      (*gy)[grid.at(c, r)] = r * o.spacing_m + jitter.uniform(-jy, jy);
    }
  }
}

// Step 2. removed[g] for each grid point: interior points drawn in a seeded order, none
// next to another.
std::vector<char> remove_points(const NetworkGeneratorOptions& o, const Grid& grid, int count) {
  std::vector<int> candidates;
  for (int c = 1; c < grid.cols - 1; ++c) {
    for (int r = 1; r < grid.rows - 1; ++r) candidates.push_back(grid.at(c, r));
  }
  Rng removal(derive_seed(o.seed, {kRemovalStream}));
  shuffle(candidates, removal);
  std::vector<char> removed(grid.size(), 0);
  int to_remove = count;
  for (int g : candidates) {
    if (to_remove == 0) break;
    const int c = g / grid.rows, r = g % grid.rows;
    bool near_removed = false;
    for (int dc = -1; dc <= 1; ++dc) {
      for (int dr = -1; dr <= 1; ++dr) {
        near_removed = near_removed || removed[grid.at(c + dc, r + dr)];
      }
    }
    if (near_removed) continue;
    removed[g] = 1;
    --to_remove;
  }
  if (to_remove != 0) throw std::logic_error("network generator: removal packing fell short");
  return removed;
}

// Step 3's input: the grid segments between the points that stay, and the cells with all
// four corners, both in grid order. `index` maps a grid point to its node.
struct GridEdges {
  std::vector<std::pair<int, int>> segments;  // (lower node, higher node)
  std::vector<std::pair<int, int>> cells;     // (column, row) of the lower-left corner
};

GridEdges grid_edges(const Grid& grid, const std::vector<char>& removed,
                     const std::vector<int>& index) {
  GridEdges out;
  auto add_segment = [&](int g, int h) { out.segments.push_back(std::minmax(index[g], index[h])); };
  auto present = [&](int c, int r) { return !removed[grid.at(c, r)]; };
  for (int c = 0; c < grid.cols; ++c) {
    for (int r = 0; r < grid.rows; ++r) {
      if (!present(c, r)) continue;
      const bool up = r + 1 < grid.rows, right = c + 1 < grid.cols;
      if (up && present(c, r + 1)) add_segment(grid.at(c, r), grid.at(c, r + 1));
      if (right && present(c + 1, r)) add_segment(grid.at(c, r), grid.at(c + 1, r));
      if (up && right && present(c, r + 1) && present(c + 1, r) && present(c + 1, r + 1)) {
        out.cells.push_back({c, r});
      }
    }
  }
  return out;
}

// Step 3. Diagonals of `count` distinct cells, cells and directions drawn from the seed.
void add_diagonals(const NetworkGeneratorOptions& o, const Grid& grid,
                   const std::vector<int>& index, int count, GridEdges* edges) {
  Rng diagonal(derive_seed(o.seed, {kDiagonalStream}));
  shuffle(edges->cells, diagonal);
  auto add_segment = [&](int g, int h) {
    edges->segments.push_back(std::minmax(index[g], index[h]));
  };
  for (int i = 0; i < count; ++i) {
    const auto [c, r] = edges->cells[i];
    if (diagonal.next() >> 63) {
      add_segment(grid.at(c, r), grid.at(c + 1, r + 1));
    } else {
      add_segment(grid.at(c, r + 1), grid.at(c + 1, r));
    }
  }
}

// Step 4 before the scaling: two arcs of one travel time per segment.
std::vector<Arc> segment_arcs(const NetworkGeneratorOptions& o, const std::vector<Node>& nodes,
                              const std::vector<std::pair<int, int>>& segments) {
  Rng speed(derive_seed(o.seed, {kSpeedStream}));
  std::vector<Arc> arcs;
  arcs.reserve(2 * segments.size());
  for (const auto& [a, b] : segments) {
    const double dx = nodes[b].x - nodes[a].x, dy = nodes[b].y - nodes[a].y;
    const double length_m = std::sqrt(dx * dx + dy * dy);
    const double speed_mps = kFreeFlowSpeedMps * speed.uniform(1 - kSpeedNoise, 1 + kSpeedNoise);
    const double travel_s = length_m / speed_mps;
    arcs.push_back({a, b, travel_s});
    arcs.push_back({b, a, travel_s});
  }
  return arcs;
}

}  // namespace

std::string generated_network_name(const NetworkGeneratorOptions& o) {
  const NetworkGeneratorOptions paper;
  const bool paper_shape =
      o.columns == paper.columns && o.rows == paper.rows && o.target_nodes == paper.target_nodes &&
      o.target_segments == paper.target_segments && o.spacing_m == paper.spacing_m &&
      o.target_left_right_s == paper.target_left_right_s;
  if (paper_shape && o.seed == paper.seed) return "paper86";
  return "generated" + std::to_string(o.target_nodes) + "-seed" + std::to_string(o.seed);
}

Network generate_network(const NetworkGeneratorOptions& o) {
  if (Status status = check_generator_options(o); !status.ok()) {
    throw std::invalid_argument(status.message());
  }
  const Grid grid{o.columns, o.rows};
  const Shape shape = shape_of(o);
  std::vector<double> gx, gy;
  jitter_points(o, grid, &gx, &gy);
  const std::vector<char> removed = remove_points(o, grid, shape.removed);

  std::vector<int> index(grid.size(), -1);
  std::vector<Node> nodes;
  for (int g = 0; g < grid.size(); ++g) {
    if (removed[g]) continue;
    index[g] = static_cast<int>(nodes.size());
    // append, not "n" + ...: GCC 12 warns falsely (-Wrestrict) on that operator+.
    nodes.push_back({std::string("n").append(std::to_string(nodes.size())), gx[g], gy[g]});
  }

  GridEdges edges = grid_edges(grid, removed, index);
  if (static_cast<int>(edges.segments.size()) != shape.grid_segments ||
      static_cast<int>(edges.cells.size()) != shape.complete_cells) {
    throw std::logic_error("network generator: grid after removal has an unexpected shape");
  }
  add_diagonals(o, grid, index, shape.diagonals, &edges);
  std::sort(edges.segments.begin(), edges.segments.end());
  std::vector<Arc> arcs = segment_arcs(o, nodes, edges.segments);

  const std::string name = generated_network_name(o);
  const Network raw(name, nodes, arcs);
  const std::vector<int> west = west_boundary(raw), east = east_boundary(raw);
  if (static_cast<int>(west.size()) != grid.rows || west.back() != grid.rows - 1 ||
      static_cast<int>(east.size()) != grid.rows || east.front() != raw.node_count() - grid.rows) {
    throw std::logic_error("network generator: the boundary bands are not the outer columns");
  }
  const double scale = o.target_left_right_s / mean_left_right_s(raw);
  for (Arc& arc : arcs) arc.travel_s *= scale;
  return Network(name, std::move(nodes), std::move(arcs));
}

}  // namespace loopscope

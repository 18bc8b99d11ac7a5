#include "sim/io/grid_generator.h"

#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "sim/base/input_limits.h"
#include "sim/rng.h"

namespace loopscope {

namespace {

constexpr double kJitterOfSpacing = 0.15;
constexpr double kSpeedNoise = 0.15;
constexpr double kArterialKph = 60.0, kLocalKph = 30.0;
constexpr int kArterialEvery = 8;

// One stream per step, so the steps' draws never shift each other.
enum Stream : uint64_t { kJitterStream = 1, kSpeedStream = 2 };

}  // namespace

bool parse_grid_size(const std::string& text, int* columns, int* rows) {
  const size_t x = text.find('x');
  if (x == std::string::npos) return false;
  const auto number = [](std::string_view s, int* out) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *out);
    return ec == std::errc() && end == s.data() + s.size() && *out > 0;
  };
  const std::string_view t(text);
  return number(t.substr(0, x), columns) && number(t.substr(x + 1), rows);
}

Status check_grid_options(const GridGeneratorOptions& o) {
  if (o.columns < 2 || o.rows < 2) {
    return Status::InvalidArgument("grid generator: the grid needs at least 2 x 2 nodes (got " +
                                   std::to_string(o.columns) + " x " + std::to_string(o.rows) +
                                   ")");
  }
  const int64_t nodes = int64_t{o.columns} * o.rows;
  const int64_t arcs = 2 * (int64_t{o.columns - 1} * o.rows + int64_t{o.rows - 1} * o.columns);
  if (nodes > limits::kMaxNodes || arcs > limits::kMaxArcs) {
    return Status::InvalidArgument("grid generator: a " + std::to_string(o.columns) + " x " +
                                   std::to_string(o.rows) + " grid has " + std::to_string(nodes) +
                                   " nodes (limit " + std::to_string(limits::kMaxNodes) + ")");
  }
  if (!std::isfinite(o.spacing_m) || !(o.spacing_m > 0)) {
    return Status::InvalidArgument("grid generator: spacing_m must be a finite number > 0");
  }
  return Status::Ok();
}

Network generate_grid_network(const GridGeneratorOptions& o) {
  const int c_count = o.columns, r_count = o.rows;
  const auto at = [r_count](int c, int r) { return c * r_count + r; };
  std::vector<Node> nodes;
  nodes.reserve(static_cast<size_t>(c_count) * static_cast<size_t>(r_count));
  Rng jitter(derive_seed(o.seed, {kJitterStream}));
  const double j = kJitterOfSpacing * o.spacing_m;
  for (int c = 0; c < c_count; ++c) {
    for (int r = 0; r < r_count; ++r) {
      const double x = c * o.spacing_m + jitter.uniform(-j, j);
      const double y = r * o.spacing_m + jitter.uniform(-j, j);
      nodes.push_back({"c" + std::to_string(c) + "r" + std::to_string(r), x, y});
    }
  }
  Rng speed(derive_seed(o.seed, {kSpeedStream}));
  std::vector<Arc> arcs;
  arcs.reserve(4 * nodes.size());
  const auto add = [&](int a, int b, bool arterial) {
    const double dx = nodes[b].x - nodes[a].x, dy = nodes[b].y - nodes[a].y;
    const double kph =
        (arterial ? kArterialKph : kLocalKph) * speed.uniform(1 - kSpeedNoise, 1 + kSpeedNoise);
    const double t = std::sqrt(dx * dx + dy * dy) / (kph / 3.6);
    arcs.push_back({a, b, t});
    arcs.push_back({b, a, t});
  };
  // Segments by (lower node, higher node): from node (c, r) up to (c, r+1), then right to
  // (c+1, r), whose index is higher.
  for (int c = 0; c < c_count; ++c) {
    for (int r = 0; r < r_count; ++r) {
      if (r + 1 < r_count) add(at(c, r), at(c, r + 1), c % kArterialEvery == 0);
      if (c + 1 < c_count) add(at(c, r), at(c + 1, r), r % kArterialEvery == 0);
    }
  }
  return Network("grid" + std::to_string(c_count) + "x" + std::to_string(r_count), std::move(nodes),
                 std::move(arcs));
}

}  // namespace loopscope

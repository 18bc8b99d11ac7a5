#include "sim/io/network_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

namespace loopscope {
namespace {

// All-pairs free-flow times, computed independently of the generator's own Dijkstra.
std::vector<std::vector<double>> floyd_warshall(const Network& g) {
  const int n = g.node_count();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> d(n, std::vector<double>(n, inf));
  for (int v = 0; v < n; ++v) d[v][v] = 0.0;
  for (const Arc& a : g.arcs()) d[a.from][a.to] = std::min(d[a.from][a.to], a.travel_s);
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
    }
  }
  return d;
}

struct TripStats {
  double min = 0, mean = 0, max = 0;
};

TripStats left_right_trips(const Network& g) {
  const auto d = floyd_warshall(g);
  TripStats s{std::numeric_limits<double>::infinity(), 0.0, 0.0};
  int pairs = 0;
  for (int w : west_boundary(g)) {
    for (int e : east_boundary(g)) {
      s.min = std::min(s.min, d[w][e]);
      s.max = std::max(s.max, d[w][e]);
      s.mean += d[w][e];
      ++pairs;
    }
  }
  s.mean /= pairs;
  return s;
}

// Every coordinate and travel time bit for bit, with the topology, in output order.
uint64_t fingerprint(const Network& g) {
  uint64_t h = 1469598103934665603ULL;  // FNV-1a
  auto add = [&h](uint64_t word) {
    for (int i = 0; i < 8; ++i) {
      h ^= (word >> (8 * i)) & 0xff;
      h *= 1099511628211ULL;
    }
  };
  for (const Node& v : g.nodes()) {
    add(std::bit_cast<uint64_t>(v.x));
    add(std::bit_cast<uint64_t>(v.y));
  }
  for (const Arc& a : g.arcs()) {
    add(static_cast<uint64_t>(a.from));
    add(static_cast<uint64_t>(a.to));
    add(std::bit_cast<uint64_t>(a.travel_s));
  }
  return h;
}

bool identical(const Network& a, const Network& b) {
  if (a.name() != b.name() || a.node_count() != b.node_count() || a.arc_count() != b.arc_count())
    return false;
  for (int v = 0; v < a.node_count(); ++v) {
    const Node &p = a.node(v), &q = b.node(v);
    if (p.id != q.id || std::bit_cast<uint64_t>(p.x) != std::bit_cast<uint64_t>(q.x) ||
        std::bit_cast<uint64_t>(p.y) != std::bit_cast<uint64_t>(q.y))
      return false;
  }
  for (int i = 0; i < a.arc_count(); ++i) {
    const Arc &p = a.arcs()[i], &q = b.arcs()[i];
    if (p.from != q.from || p.to != q.to ||
        std::bit_cast<uint64_t>(p.travel_s) != std::bit_cast<uint64_t>(q.travel_s))
      return false;
  }
  return true;
}

class NetworkGeneratorDefault : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { network_ = new Network(generate_network()); }
  static void TearDownTestSuite() {
    delete network_;
    network_ = nullptr;
  }
  static const Network& net() { return *network_; }

 private:
  static inline Network* network_ = nullptr;
};

TEST_F(NetworkGeneratorDefault, HasThePapersCounts) {
  EXPECT_EQ(net().name(), "paper86");
  EXPECT_EQ(net().node_count(), 86);
  EXPECT_EQ(net().two_way_segment_count(), 161);
  EXPECT_EQ(net().arc_count(), 322);
  EXPECT_TRUE(strongly_connected(net()));
  EXPECT_TRUE(check_network(net().nodes(), net().arcs()).ok());
  for (int v = 0; v < net().node_count(); ++v) {
    EXPECT_EQ(net().node(v).id, std::string("n").append(std::to_string(v)));
  }
}

TEST_F(NetworkGeneratorDefault, ArcsComeInForwardReversePairsOfOneTravelTime) {
  const auto& arcs = net().arcs();
  ASSERT_EQ(arcs.size() % 2, 0u);
  for (size_t i = 0; i < arcs.size(); i += 2) {
    EXPECT_LT(arcs[i].from, arcs[i].to);
    EXPECT_EQ(arcs[i + 1].from, arcs[i].to);
    EXPECT_EQ(arcs[i + 1].to, arcs[i].from);
    EXPECT_EQ(arcs[i + 1].travel_s, arcs[i].travel_s);
    if (i > 0) {  // segments sorted by (lower node, higher node), no duplicates
      EXPECT_LT(std::make_pair(arcs[i - 2].from, arcs[i - 2].to),
                std::make_pair(arcs[i].from, arcs[i].to));
    }
  }
  for (const Arc& a : arcs) EXPECT_EQ(net().arc_travel_s(a.to, a.from), a.travel_s);
}

TEST_F(NetworkGeneratorDefault, NoTwoSegmentsShareATravelTime) {
  std::vector<double> times;
  for (size_t i = 0; i < net().arcs().size(); i += 2) times.push_back(net().arcs()[i].travel_s);
  std::sort(times.begin(), times.end());
  EXPECT_EQ(std::adjacent_find(times.begin(), times.end()), times.end());
}

TEST_F(NetworkGeneratorDefault, SegmentsNeverCross) {
  auto orient = [](const Node& a, const Node& b, const Node& c) {
    const double cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    return (cross > 0) - (cross < 0);
  };
  const auto& arcs = net().arcs();
  for (size_t i = 0; i < arcs.size(); i += 2) {
    for (size_t j = i + 2; j < arcs.size(); j += 2) {
      const int a = arcs[i].from, b = arcs[i].to, c = arcs[j].from, d = arcs[j].to;
      if (a == c || a == d || b == c || b == d) continue;
      const Node &p = net().node(a), &q = net().node(b), &r = net().node(c), &s = net().node(d);
      const bool cross =
          orient(p, q, r) * orient(p, q, s) < 0 && orient(r, s, p) * orient(r, s, q) < 0;
      EXPECT_FALSE(cross) << net().node(a).id << "-" << net().node(b).id << " crosses "
                          << net().node(c).id << "-" << net().node(d).id;
    }
  }
}

TEST_F(NetworkGeneratorDefault, BoundariesAreTheOuterGridColumns) {
  const std::vector<int> west = west_boundary(net()), east = east_boundary(net());
  // Column-major ids and no removal in the outer columns: n0..n8 west, n77..n85 east.
  std::vector<int> first(9), last(9);
  std::iota(first.begin(), first.end(), 0);
  std::iota(last.begin(), last.end(), 77);
  EXPECT_EQ(west, first);
  EXPECT_EQ(east, last);
  // Each band holds one column: every other node is well outside it, not just barely.
  const double band = 0.05 * (net().max_x() - net().min_x());
  for (int v = 9; v < 77; ++v) {
    EXPECT_GT(net().node(v).x - net().min_x(), band + 10.0) << net().node(v).id;
    EXPECT_GT(net().max_x() - net().node(v).x, band + 10.0) << net().node(v).id;
  }
}

TEST_F(NetworkGeneratorDefault, LeftRightTripsMatchConfig1) {
  const TripStats s = left_right_trips(net());
  EXPECT_NEAR(s.mean, 22.5, 1e-9);  // calibrated to docs/model.md's mean west-to-east trip
  // Measured 17.5 s and 30.6 s (17.1-18.0 and 30.2-30.9 over other seeds).
  EXPECT_GE(s.min, 15.0);
  EXPECT_LE(s.max, 35.0);
}

// Pins the shipped network: a change here means assets/ must be regenerated, and a failure on
// another machine means the generator is not platform independent.
TEST_F(NetworkGeneratorDefault, IsPinned) { EXPECT_EQ(fingerprint(net()), 0xdad656ec8c31b11bULL); }

TEST(NetworkGenerator, SameSeedGivesTheSameNetworkBitForBit) {
  NetworkGeneratorOptions options;
  options.seed = 5;
  EXPECT_TRUE(identical(generate_network(options), generate_network(options)));
  EXPECT_TRUE(identical(generate_network(), generate_network({})));
}

TEST(NetworkGenerator, DifferentSeedGivesADifferentNetwork) {
  NetworkGeneratorOptions options;
  options.seed = 86162;
  const Network other = generate_network(options);
  EXPECT_FALSE(identical(generate_network(), other));
  // Another seed's network is not the paper's, and is not named as if it were.
  EXPECT_EQ(other.name(), "generated86-seed86162");
  EXPECT_EQ(generated_network_name(NetworkGeneratorOptions{}), "paper86");
  EXPECT_NE(fingerprint(generate_network()), fingerprint(other));
  // Counts and calibration hold for any seed, not just the shipped one.
  EXPECT_EQ(other.node_count(), 86);
  EXPECT_EQ(other.two_way_segment_count(), 161);
  EXPECT_TRUE(strongly_connected(other));
  EXPECT_NEAR(left_right_trips(other).mean, 22.5, 1e-9);
}

TEST(NetworkGenerator, ManySeedsKeepTheInvariants) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    NetworkGeneratorOptions options;
    options.seed = seed;
    const Network g = generate_network(options);
    EXPECT_EQ(g.node_count(), 86) << seed;
    EXPECT_EQ(g.two_way_segment_count(), 161) << seed;
    EXPECT_TRUE(strongly_connected(g)) << seed;
    EXPECT_EQ(west_boundary(g).size(), 9u) << seed;
    EXPECT_EQ(east_boundary(g).size(), 9u) << seed;
    const TripStats s = left_right_trips(g);
    EXPECT_NEAR(s.mean, 22.5, 1e-9) << seed;
    EXPECT_GE(s.min, 15.0) << seed;
    EXPECT_LE(s.max, 35.0) << seed;
  }
}

TEST(NetworkGenerator, OtherShapesMeetTheirTargets) {
  NetworkGeneratorOptions options;
  options.columns = 6;
  options.rows = 5;
  options.target_nodes = 29;     // one point removed: 49 - 4 = 45 grid segments
  options.target_segments = 50;  // + 5 diagonals
  options.target_left_right_s = 10.0;
  ASSERT_TRUE(check_generator_options(options).ok()) << check_generator_options(options).message();
  const Network g = generate_network(options);
  EXPECT_EQ(g.node_count(), 29);
  EXPECT_EQ(g.two_way_segment_count(), 50);
  EXPECT_TRUE(strongly_connected(g));
  EXPECT_EQ(west_boundary(g).size(), 5u);
  EXPECT_EQ(east_boundary(g).size(), 5u);
  EXPECT_NEAR(left_right_trips(g).mean, 10.0, 1e-9);
}

TEST(NetworkGenerator, RefusesTargetsTheGridCannotMeet) {
  auto refused = [](auto change) {
    NetworkGeneratorOptions options;
    change(options);
    return !check_generator_options(options).ok();
  };
  EXPECT_FALSE(refused([](NetworkGeneratorOptions&) {}));
  EXPECT_TRUE(refused([](NetworkGeneratorOptions& o) { o.target_nodes = 91; }));
  EXPECT_TRUE(refused([](NetworkGeneratorOptions& o) { o.target_nodes = 80; }));
  EXPECT_TRUE(refused([](NetworkGeneratorOptions& o) { o.target_segments = 144; }));
  EXPECT_TRUE(refused([](NetworkGeneratorOptions& o) { o.target_segments = 300; }));
  EXPECT_TRUE(refused([](NetworkGeneratorOptions& o) { o.columns = 2; }));
  EXPECT_TRUE(refused([](NetworkGeneratorOptions& o) { o.columns = 17; }));
  EXPECT_TRUE(refused([](NetworkGeneratorOptions& o) { o.spacing_m = 0; }));
  EXPECT_TRUE(refused([](NetworkGeneratorOptions& o) { o.target_left_right_s = -1; }));
  NetworkGeneratorOptions bad;
  bad.target_nodes = 91;
  EXPECT_THROW(generate_network(bad), std::invalid_argument);
}

}  // namespace
}  // namespace loopscope

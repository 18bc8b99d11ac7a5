#pragma once
// The small fixed traces the frame and figure tests draw (tests/data/traces/render_*.jsonl),
// and how they were made: the simulator on hand-built networks, so they are small and
// their moments are known. render_fixtures_test.cpp checks the committed files are what
// this code makes, and rewrites them with UPDATE_GOLDEN=1.
//
//  - render_loop: the loop network (tests/sim/test_support.h), obstacles on A and B for
//    the whole run, two vehicles S -> D under Config 4 (horizon 90 s). Both loop A, B,
//    A, B, ...: Figure 4's situation in miniature.
//  - render_grid: a 6 x 4 grid, 8 vehicles west -> east, four obstacles of which one
//    opens at 5 s and clears at 20 s (active and cleared looks), Config 6 (memory).
//  - render_empty: the grid with no vehicles (an error for `render frames`).

#include <string>

#include "sim/config.h"
#include "sim/engine.h"
#include "sim/network.h"
#include "sim/scenario.h"
#include "sim/base/status.h"
#include "sim/io/trace_writer.h"
#include "tests/sim/test_support.h"

namespace loopscope::testing {

inline std::string render_trace_path(const std::string& name) {
  return std::string(LOOPSCOPE_TEST_DATA) + "/traces/" + name + ".jsonl";
}

// Loop network nodes, by name.
constexpr int kRenderLoopA = kLoopA, kRenderLoopB = kLoopB, kRenderLoopP = kLoopP;

inline Network render_grid_network() {
  constexpr int kCols = 6, kRows = 4;
  std::vector<std::pair<double, double>> xy;
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < kCols; ++c) xy.emplace_back(100.0 * c, 80.0 * r);
  }
  std::vector<Segment> segments;
  const auto id = [&](int c, int r) { return r * kCols + c; };
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < kCols; ++c) {
      // Travel times vary a little, so no two routes tie.
      const double noise = 0.1 * ((c * 7 + r * 3) % 5);
      if (c + 1 < kCols) segments.push_back({id(c, r), id(c + 1, r), 5.0 + noise});
      if (r + 1 < kRows) segments.push_back({id(c, r), id(c, r + 1), 4.0 + noise});
    }
  }
  return two_way_network(xy, segments);
}

struct RenderFixture {
  Network network;
  Scenario scenario;
  Config config;
};

inline RenderFixture render_fixture(const std::string& name) {
  RenderFixture f;
  if (name == "render_loop") {
    f.network = loop_network();
    f.scenario.vehicles = {{kLoopS, kLoopD, 0.0}, {kLoopS, kLoopD, 1.0}};
    f.scenario.obstacles = {{kLoopA}, {kLoopB}};
    f.config = config_by_id(4);
    f.config.horizon_s = 90.0;
  } else {
    f.network = render_grid_network();
    if (name == "render_grid") {
      for (int k = 0; k < 8; ++k) {  // west column to east column, two rows apart
        const int row = k % 4;
        const int to_row = k < 4 ? row : (row + 2) % 4;
        f.scenario.vehicles.push_back({row * 6, to_row * 6 + 5, 0.8 * k});
      }
      f.scenario.obstacles = {{8, 0.0}, {15, 0.0}, {20, 0.0}, {9, 5.0, 20.0}};
    }
    f.config = config_by_id(6);
    f.config.horizon_s = 60.0;
  }
  return f;
}

// Runs the fixture and writes its trace to `path`.
inline Status write_render_fixture(const std::string& name, const std::string& path) {
  const RenderFixture f = render_fixture(name);
  TraceWriter writer(path);
  TraceHeaderInfo info;
  info.seed = 0;
  if (Status s = writer.begin(f.network, f.scenario, f.config, info); !s.ok()) return s;
  Engine engine(f.network);
  const RunMetrics metrics = engine.run(f.scenario, f.config, &writer);
  return writer.commit(metrics);
}

}  // namespace loopscope::testing

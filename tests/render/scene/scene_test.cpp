#include "render/scene/scene.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/scene/camera.h"
#include "render/scene/scene_draw_list.h"
#include "render/scene/scene_style.h"
#include "sim/engine.h"
#include "sim/io/trace_writer.h"
#include "tests/render/render_fixtures.h"

namespace loopscope {
namespace {

Timeline load(const std::string& name) {
  Timeline t;
  const Status s = Timeline::load(testing::render_trace_path(name), &t);
  EXPECT_TRUE(s.ok()) << s.message();
  return t;
}

TEST(Scene, VehiclesAreWhereTheReplayStateSaysWithTheirColoursAndHeadings) {
  const Timeline timeline = load("render_loop");
  SceneBuilder builder(timeline);
  Scene scene;
  builder.build(13.5, SceneOptions(), &scene);
  ASSERT_EQ(scene.vehicles.size(), 2u);
  const TraceState& state = builder.state();
  for (const SceneVehicle& v : scene.vehicles) {
    EXPECT_EQ(v.x, state.vehicles[v.id].x);
    EXPECT_EQ(v.y, state.vehicles[v.id].y);
    EXPECT_EQ(v.heading, state.vehicles[v.id].heading);
    EXPECT_EQ(v.color, vehicle_color(v.id));
  }
  // At 13.5 s both back off from A (20,5) to P (10,0): they left A at 12 and 13 s.
  EXPECT_EQ(scene.vehicles[0].status, VehiclePhase::kBacktracking);
  EXPECT_EQ(scene.vehicles[1].status, VehiclePhase::kBacktracking);
  EXPECT_EQ(scene.hud.config_id, 4);
  EXPECT_EQ(scene.hud.config_name, "reroute-no-memory");
  EXPECT_EQ(scene.hud.vehicle_count, 2);
}

TEST(Scene, RoadsAreEachTwoWaySegmentOnceAndObstaclesAreActive) {
  const Timeline timeline = load("render_loop");
  SceneBuilder builder(timeline);
  Scene scene;
  builder.build(5.0, SceneOptions(), &scene);
  EXPECT_EQ(scene.nodes.size(), 6u);
  ASSERT_EQ(scene.roads.size(), 7u);
  for (const SceneRoad& r : scene.roads) EXPECT_TRUE(r.two_way);
  ASSERT_EQ(scene.obstacles.size(), 2u);
  EXPECT_EQ(scene.obstacles[0], (SceneObstacle{testing::kRenderLoopA, true}));
  EXPECT_EQ(scene.obstacles[1], (SceneObstacle{testing::kRenderLoopB, true}));
  EXPECT_EQ(scene.hud.counters.blocked, 2);
}

TEST(Scene, FocusedVehiclesGetTheirRouteAndOthersCanBeMuted) {
  const Timeline timeline = load("render_loop");
  SceneBuilder builder(timeline);
  SceneOptions options;
  options.focus = {1};
  options.focus_colors = {kHighlightColors[1]};
  options.mute_unfocused = true;
  Scene scene;
  builder.build(13.5, options, &scene);
  ASSERT_EQ(scene.routes.size(), 1u);
  EXPECT_EQ(scene.routes[0].vehicle, 1);
  EXPECT_EQ(scene.routes[0].nodes, builder.state().vehicles[1].route);
  EXPECT_EQ(scene.routes[0].color, kHighlightColors[1]);
  ASSERT_EQ(scene.trails.size(), 1u) << "muted vehicles have no trail";
  EXPECT_EQ(scene.trails[0].vehicle, 1);
  EXPECT_TRUE(scene.vehicles[0].muted);
  EXPECT_TRUE(scene.vehicles[1].focused);
  EXPECT_TRUE(scene.memories.empty()) << "Config 4 keeps no memory";
}

TEST(Scene, ObstaclesArePendingThenActiveThenClearedAndMemoryIsShown) {
  const Timeline timeline = load("render_grid");
  SceneBuilder builder(timeline);
  SceneOptions options;
  options.focus = {0, 1, 2, 3, 4, 5, 6, 7};
  Scene scene;
  const auto look_of = [&](int node) {
    for (const SceneObstacle& o : scene.obstacles) {
      if (o.node == node) return o.active ? 1 : 0;
    }
    return -1;  // not drawn
  };
  builder.build(2.0, options, &scene);
  EXPECT_EQ(look_of(9), -1) << "its window opens at 5 s";
  EXPECT_EQ(look_of(8), 1);
  builder.build(10.0, options, &scene);
  EXPECT_EQ(look_of(9), 1);
  builder.build(25.0, options, &scene);
  EXPECT_EQ(look_of(9), 0) << "cleared at 20 s";
  builder.build(15.0, options, &scene);
  ASSERT_FALSE(scene.memories.empty()) << "Config 6 vehicles remember broadcast obstacles";
  for (const SceneMemory& m : scene.memories) {
    EXPECT_EQ(m.nodes, builder.state().vehicles[m.vehicle].memory);
  }
}

TEST(Scene, NodeLabelsSayTheFilesIds) {
  // The loop trace with its nodes named as a user's GraphML would name them.
  std::ifstream in(testing::render_trace_path("render_loop"));
  std::string header, rest, line;
  std::getline(in, header);
  while (std::getline(in, line)) rest += line + "\n";
  auto j = nlohmann::json::parse(header);
  for (auto& node : j["network"]["nodes"]) node["id"] = "x" + node["id"].get<std::string>();
  const std::string path =
      (std::filesystem::temp_directory_path() / "loopscope_scene_node_ids.jsonl").string();
  std::ofstream(path) << j.dump() << "\n" << rest;
  Timeline timeline;
  ASSERT_TRUE(Timeline::load(path, &timeline).ok());
  std::filesystem::remove(path);

  SceneBuilder builder(timeline);
  SceneOptions options;
  options.node_labels = true;
  Scene scene;
  builder.build(13.5, options, &scene);
  CameraOptions co;
  co.viewport = {0, 0, 640, 360};
  DrawList list;
  append_scene_labels(scene, Camera::fit({scene.min_x, scene.min_y, scene.max_x, scene.max_y}, co),
                      SceneStyle(), &list);
  std::vector<std::string> texts;
  for (const DrawCommand& item : list.commands) {
    if (const auto* t = std::get_if<TextShape>(&item)) texts.push_back(t->text);
  }
  ASSERT_EQ(texts.size(), scene.nodes.size());
  EXPECT_EQ(texts[testing::kRenderLoopA], "xn" + std::to_string(testing::kRenderLoopA));
  EXPECT_EQ(texts[0], "xn0");
}

TEST(Scene, DecayingMemoryFadesAndFalseReportsAreDrawnApartFromObstacles) {
  // The loop network under Config 6 with memory lapsing after 20 s, and an attacker (vehicle
  // 1, departing late) reporting node C at 1 s: C is a false obstacle, never a real one.
  testing::RenderFixture f = testing::render_fixture("render_loop");
  f.config = config_by_id(6);
  f.config.horizon_s = 90.0;
  f.config.mechanisms.memory.policy = MemoryPolicy::kExpiry;
  f.config.mechanisms.memory.delta_s = 20.0;
  f.scenario.vehicles[1].depart_s = 60.0;
  f.scenario.vehicles[1].attacker = true;
  f.scenario.false_reports = {{1, testing::kLoopC, 1.0}};
  const std::string path = std::string(LOOPSCOPE_TEST_BUILD_DIR) + "/scene_mechanisms.jsonl";
  {
    TraceWriter writer(path);
    ASSERT_TRUE(writer.begin(f.network, f.scenario, f.config, TraceHeaderInfo{}).ok());
    Engine engine(f.network);
    ASSERT_TRUE(writer.commit(engine.run(f.scenario, f.config, &writer)).ok());
  }
  Timeline timeline;
  ASSERT_TRUE(Timeline::load(path, &timeline).ok());
  SceneBuilder builder(timeline);
  SceneOptions options;
  options.focus = {0};
  Scene scene;
  builder.build(0.5, options, &scene);
  EXPECT_TRUE(scene.false_obstacles.empty()) << "not reported yet";
  builder.build(6.0, options, &scene);
  EXPECT_EQ(scene.false_obstacles, (std::vector<int>{testing::kLoopC}));
  for (const SceneObstacle& o : scene.obstacles) EXPECT_NE(o.node, testing::kLoopC);
  ASSERT_EQ(scene.memories.size(), 1u);
  const SceneMemory& m = scene.memories[0];
  ASSERT_EQ(m.fade.size(), m.nodes.size());
  ASSERT_EQ(m.false_report.size(), m.nodes.size());
  for (size_t k = 0; k < m.nodes.size(); ++k) {
    EXPECT_GE(m.fade[k], 0.0);
    EXPECT_LE(m.fade[k], 1.0);
    EXPECT_EQ(m.false_report[k] != 0, m.nodes[k] == testing::kLoopC) << m.nodes[k];
  }
}

TEST(Scene, MedianRoadLengthIsTheMiddleRoadMeasuredAlongItsShape) {
  Scene scene;
  EXPECT_EQ(median_road_length(scene), 0.0);  // no roads
  scene.nodes = {{0, 0}, {3, 0}, {3, 4}, {0, 4}};
  SceneRoad straight3{0, 1, true, {}};                   // 3 m
  SceneRoad straight5{0, 2, true, {}};                   // 5 m, corner to corner
  SceneRoad bent{1, 3, true, {{3, 0}, {3, 4}, {0, 4}}};  // 0 + 4 + 3 + 0 = 7 m along its shape
  SceneRoad straight4{1, 2, true, {}};                   // 4 m
  scene.roads = {bent};
  EXPECT_DOUBLE_EQ(median_road_length(scene), 7.0);  // its shape, not the 5 m between its ends
  scene.roads = {straight5, bent, straight3};
  EXPECT_DOUBLE_EQ(median_road_length(scene), 5.0);
  scene.roads = {straight5, bent, straight3, straight4};  // an even count: the upper middle
  EXPECT_DOUBLE_EQ(median_road_length(scene), 5.0);
}

TEST(Scene, TheSameMomentGivesTheSameScene) {
  const Timeline timeline = load("render_grid");
  SceneBuilder a(timeline), b(timeline);
  SceneOptions options;
  options.focus = {2};
  Scene x, y;
  a.build(17.25, options, &x);
  b.build(3.0, options, &y);  // a builder reused for another moment first
  b.build(17.25, options, &y);
  EXPECT_EQ(x.vehicles, y.vehicles);
  EXPECT_EQ(x.trails, y.trails);
  EXPECT_EQ(x.routes, y.routes);
  EXPECT_EQ(x.obstacles, y.obstacles);
  // And back to a moment with fewer trails, in a scene that held more (its buffers reused).
  Scene early;
  a.build(3.0, options, &early);
  b.build(3.0, options, &y);
  ASSERT_LT(early.trails.size(), x.trails.size());
  EXPECT_EQ(early.trails, y.trails);
  EXPECT_EQ(early.vehicles, y.vehicles);
}

}  // namespace
}  // namespace loopscope

namespace loopscope {
namespace {

// A network whose arc 0 -> 1 bends through (50, 40): the road is drawn as that polyline, from
// a gzip trace (docs/trace.md: the header carries the shape).
TEST(Scene, CurvedRoadsAreDrawnAsTheirPolylinesFromAGzipTrace) {
  NetworkExtras extras;
  extras.arc_via = {{{50.0, 40.0}}, {{50.0, 40.0}}, {}, {}};
  const Network g("bend", {{"a", 0, 0}, {"b", 100, 0}, {"c", 100, 60}},
                  {{0, 1, 5.0}, {1, 0, 5.0}, {1, 2, 4.0}, {2, 1, 4.0}}, extras);
  Scenario scenario;
  scenario.vehicles = {{0, 2, 0.0}};
  Config config = config_by_id(1);
  config.horizon_s = 30.0;
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("loopscope_scene_bend_" + std::to_string(::getpid()) + ".jsonl.gz"))
                               .string();
  TraceWriter writer(path);
  ASSERT_TRUE(writer.begin(g, scenario, config, TraceHeaderInfo{}).ok());
  Engine engine(g);
  ASSERT_TRUE(writer.commit(engine.run(scenario, config, &writer)).ok());
  Timeline timeline;
  const Status s = Timeline::load(path, &timeline);
  std::filesystem::remove(path);
  ASSERT_TRUE(s.ok()) << s.message();
  SceneBuilder builder(timeline);
  Scene scene;
  builder.build(1.0, SceneOptions(), &scene);
  ASSERT_EQ(scene.roads.size(), 2u);
  EXPECT_EQ(scene.roads[0].via, (std::vector<Point>{{50.0, 40.0}}));
  EXPECT_TRUE(scene.roads[1].via.empty());

  const SceneStyle style = scene_style_for_page(576, 360);
  CameraOptions c;
  const Camera camera = Camera::fit({scene.min_x, scene.min_y, scene.max_x, scene.max_y}, c);
  DrawList list;
  append_scene_map(scene, camera, style, &list);
  std::vector<size_t> road_points;
  for (const DrawCommand& command : list.commands) {
    const auto* p = std::get_if<PathShape>(&command);
    if (p && !p->closed && p->stroke.color == style.road) road_points.push_back(p->points.size());
  }
  ASSERT_EQ(road_points.size(), 2u);
  EXPECT_EQ(road_points[0], 3u);  // a, the bend, b
  EXPECT_EQ(road_points[1], 2u);  // a straight road is still one segment
}

}  // namespace
}  // namespace loopscope

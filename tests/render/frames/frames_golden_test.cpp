// Frames of the small fixed traces (tests/data/traces/render_*.jsonl) drawn by both
// backends and compared with tests/golden/frames/*.png (the tolerance of
// tests/render/golden_image.h; UPDATE_GOLDEN=1 ctest -R golden rewrites them). Beside the
// goldens: GL and Cairo agree on each frame, a vehicle is drawn where the camera puts it,
// and the same frame is the same bytes twice and on one or two threads.

#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "render/frames/frame_sequence.h"
#include "tests/render/golden_image.h"
#include "tests/render/render_fixtures.h"

namespace loopscope {
namespace {

struct GoldenFrame {
  const char* name;   // golden file stem, under frames/
  const char* trace;  // fixture
  double t;
  int follow = -1;
  std::vector<int> focus;
  bool labels = false;
  int width = 480, height = 270;
};

// Both loop vehicles backing off from A with their new routes round it; the grid mid-run
// with memories, trails and a cleared obstacle; the grid followed on an odd-sized frame.
const std::vector<GoldenFrame>& frames_to_draw() {
  static const std::vector<GoldenFrame> frames = {
      {"loop_t13_5", "render_loop", 13.5, -1, {0, 1}, true},
      {"grid_t24", "render_grid", 24.0, -1, {2}, false},
      {"grid_follow3_t14", "render_grid", 14.0, 3, {}, true, 321, 241},
  };
  return frames;
}

class FramesTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fonts_ = new FontSet();
    ASSERT_TRUE(load_font_set(std::string(LOOPSCOPE_ASSET_DIR) + "/fonts", fonts_).ok());
    timelines_ = new std::map<std::string, Timeline>();
    for (const char* name : {"render_loop", "render_grid", "render_empty"}) {
      const Status s = Timeline::load(testing::render_trace_path(name), &(*timelines_)[name]);
      ASSERT_TRUE(s.ok()) << s.message();
    }
  }
  static void TearDownTestSuite() {
    delete fonts_;
    delete timelines_;
  }

  static FrameSequenceOptions options_for(const GoldenFrame& f, FrameBackend backend) {
    FrameSequenceOptions o;
    o.backend = backend;
    o.frame.width = f.width;
    o.frame.height = f.height;
    o.frame.follow = f.follow;
    o.frame.zoom = f.follow >= 0 ? 2.0 : 1.0;
    o.frame.scene.focus = f.focus;
    o.frame.scene.node_labels = f.labels;
    o.frame.scene.vehicle_labels = f.labels;
    return o;
  }

  static Status draw(const GoldenFrame& f, FrameBackend backend, RgbaImage* out,
                     std::unique_ptr<SequenceFrameRenderer>* keep = nullptr) {
    std::unique_ptr<SequenceFrameRenderer> r;
    const Status s =
        SequenceFrameRenderer::create(timeline(f.trace), *fonts_, options_for(f, backend), &r);
    if (!s.ok()) return s;
    const Status d = r->render_at(f.t, out);
    if (keep) *keep = std::move(r);
    return d;
  }

  static const Timeline& timeline(const std::string& name) { return timelines_->at(name); }

  static FontSet* fonts_;
  static std::map<std::string, Timeline>* timelines_;
};

FontSet* FramesTest::fonts_ = nullptr;
std::map<std::string, Timeline>* FramesTest::timelines_ = nullptr;

// The suites that compare with golden files are named so that `ctest -R golden` (and
// UPDATE_GOLDEN=1 ctest -R golden) picks exactly them.
class golden_frames : public FramesTest {};

TEST_F(golden_frames, EachBackendMatchesItsImages) {
  for (const GoldenFrame& f : frames_to_draw()) {
    for (FrameBackend backend : {FrameBackend::kGl, FrameBackend::kCairo}) {
      RgbaImage image;
      const Status s = draw(f, backend, &image);
      ASSERT_TRUE(s.ok()) << s.message();
      EXPECT_EQ(image.width, f.width);
      EXPECT_EQ(image.height, f.height);
      EXPECT_TRUE(testing::matches_golden(
          image, std::string("frames/") + f.name + "_" + frame_backend_name(backend)));
    }
  }
}

TEST_F(FramesTest, GlAndCairoDrawTheSameFrameWithinTolerance) {
  // Text is Cairo's in both; shapes differ only in how edges are anti-aliased.
  testing::GoldenTolerance between;
  between.max_channel_rms = 6.0;
  between.max_bad_fraction = 0.01;
  for (const GoldenFrame& f : frames_to_draw()) {
    RgbaImage gl, cairo;
    ASSERT_TRUE(draw(f, FrameBackend::kGl, &gl).ok());
    ASSERT_TRUE(draw(f, FrameBackend::kCairo, &cairo).ok());
    const testing::ImageDifference d = testing::compare_images(gl, cairo, 64);
    EXPECT_TRUE(testing::within(d, between))
        << f.name << ": RMS " << d.max_channel_rms << ", " << 100 * d.bad_fraction
        << "% of pixels differ by more than 64";
  }
}

TEST_F(FramesTest, AVehicleIsDrawnWhereTheCameraPutsIt) {
  for (const GoldenFrame& f : frames_to_draw()) {
    for (FrameBackend backend : {FrameBackend::kGl, FrameBackend::kCairo}) {
      RgbaImage image;
      std::unique_ptr<SequenceFrameRenderer> r;
      ASSERT_TRUE(draw(f, backend, &image, &r).ok());
      const Scene& scene = r->builder().scene();
      const Camera& camera = r->builder().camera();
      ASSERT_FALSE(scene.vehicles.empty()) << f.name;
      // The topmost vehicle (drawn last) at its arrow's centroid, a little ahead of its
      // position (the arrow runs from 0.45 behind to 0.55 ahead of it).
      const SceneVehicle& v = scene.vehicles.back();
      const Point p = camera.to_page(v.x, v.y);
      const double ahead = 0.1 * r->builder().style().u(r->builder().style().vehicle_length);
      const int px = static_cast<int>(std::floor(p.x + ahead * std::cos(v.heading)));
      const int py = static_cast<int>(std::floor(p.y - ahead * std::sin(v.heading)));
      ASSERT_TRUE(px >= 0 && py >= 0 && px < image.width && py < image.height) << f.name;
      const uint8_t* pixel = image.at(px, py);
      const Color want = v.color;
      const int diff =
          std::abs(pixel[0] - want.r) + std::abs(pixel[1] - want.g) + std::abs(pixel[2] - want.b);
      EXPECT_LT(diff, 60) << f.name << " " << frame_backend_name(backend) << ": vehicle " << v.id
                          << " at (" << px << ", " << py << ") is " << int(pixel[0]) << ","
                          << int(pixel[1]) << "," << int(pixel[2]);
      if (f.follow >= 0) {
        // Following: the vehicle is at the centre of the map area.
        const Rect& map = camera.viewport();
        const Point followed = camera.to_page(r->builder().state().vehicles[f.follow].x,
                                              r->builder().state().vehicles[f.follow].y);
        EXPECT_DOUBLE_EQ(followed.x, map.x + 0.5 * map.width);
        EXPECT_DOUBLE_EQ(followed.y, map.y + 0.5 * map.height);
      }
    }
  }
}

TEST_F(FramesTest, TheSameFrameTwiceIsTheSameBytes) {
  const GoldenFrame& f = frames_to_draw()[1];
  for (FrameBackend backend : {FrameBackend::kGl, FrameBackend::kCairo}) {
    std::unique_ptr<SequenceFrameRenderer> r;
    ASSERT_TRUE(
        SequenceFrameRenderer::create(timeline(f.trace), *fonts_, options_for(f, backend), &r)
            .ok());
    RgbaImage a, b, c;
    ASSERT_TRUE(r->render_at(f.t, &a).ok());
    ASSERT_TRUE(r->render_at(f.t + 7.0, &b).ok());  // another frame in between
    ASSERT_TRUE(r->render_at(f.t, &c).ok());
    EXPECT_TRUE(a == c) << frame_backend_name(backend);
    EXPECT_FALSE(a == b) << "a moment later looks different";
  }
}

TEST_F(FramesTest, OneAndTwoThreadsGiveTheSameFrames) {
  for (FrameBackend backend : {FrameBackend::kGl, FrameBackend::kCairo}) {
    FrameSequenceOptions o = options_for(frames_to_draw()[1], backend);
    o.from_s = 10.0;
    o.to_s = 16.0;
    o.fps = 2.0;
    o.speed = 1.0;
    FramePlan plan;
    ASSERT_TRUE(plan_frame_sequence(timeline("render_grid"), o, &plan).ok());
    ASSERT_EQ(plan.count, 13);
    std::vector<RgbaImage> one, two;
    for (auto [workers, frames] : {std::pair{1, &one}, std::pair{2, &two}}) {
      // clang 14 cannot capture a structured binding; capture a plain copy.
      std::vector<RgbaImage>* out = frames;
      std::vector<int> order;
      const Status s = render_frame_sequence(timeline("render_grid"), *fonts_, o, plan, workers,
                                             [&](int index, const RgbaImage& image) {
                                               order.push_back(index);
                                               out->push_back(image);
                                               return Status::Ok();
                                             });
      ASSERT_TRUE(s.ok()) << s.message();
      for (int i = 0; i < plan.count; ++i) EXPECT_EQ(order[i], i) << "in order";
    }
    ASSERT_EQ(one.size(), two.size());
    for (size_t i = 0; i < one.size(); ++i) EXPECT_TRUE(one[i] == two[i]) << "frame " << i;
  }
}

}  // namespace
}  // namespace loopscope

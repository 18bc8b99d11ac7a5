// The story video of the loop fixture (tests/data/traces/render_loop.jsonl, vehicle 0 looping
// between A and B): the frame plan with its cards, the cues and their WebVTT text exactly,
// golden frames of a title card, a captioned frame and an end card, and the followed
// vehicle's pixels where the camera puts it, in its colour (the others muted grey).
#include "render/frames/story_video.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "render/frames/frame_sequence.h"
#include "render/scene/story_overlay.h"
#include "replay/loop_window.h"
#include "replay/vehicle_story.h"
#include "sim/node_names.h"
#include "tests/render/golden_image.h"
#include "tests/render/render_fixtures.h"

namespace loopscope {
namespace {

struct Fixture {
  Timeline timeline;
  FontSet fonts;
  VehicleStory story;
  LoopEpisode episode;
};

const Fixture& fixture() {
  static const Fixture* f = [] {
    auto* x = new Fixture();
    const std::string path = testing::render_trace_path("render_loop");
    EXPECT_TRUE(Timeline::load(path, &x->timeline).ok());
    EXPECT_TRUE(load_font_set(std::string(LOOPSCOPE_ASSET_DIR) + "/fonts", &x->fonts).ok());
    EXPECT_TRUE(read_vehicle_story(path, 0, &x->story).ok());
    EXPECT_TRUE(loop_episode_during(x->timeline, 0, 0.0, 90.0, &x->episode));
    return x;
  }();
  return *f;
}

// 10 fps at 5 sim seconds a video second from t = 1 to t = 41: 81 frames.
FramePlan clip_plan() {
  FramePlan p;
  p.from_s = 1.0;
  p.to_s = 41.0;
  p.step_s = 0.5;
  p.count = 81;
  return p;
}

FrameSequenceOptions story_options(bool colour_all = false) {
  const Fixture& f = fixture();
  FrameSequenceOptions o;
  o.backend = FrameBackend::kGl;
  o.frame.width = 480;
  o.frame.height = 270;
  o.frame.follow = 0;
  o.frame.zoom = 0.8;
  FrameStoryOptions so;
  so.vehicle = 0;
  so.colour_all = colour_all;
  so.window_from_s = 1.0;
  so.window_to_s = 41.0;
  so.flash_s = 3.0;
  so.episode = &f.episode;
  o.frame.story = std::make_shared<const FrameStory>(make_frame_story(f.timeline, f.story, so));
  return o;
}

TEST(StoryVideo, CardsFrameTheClip) {
  const StoryVideoPlan plan = plan_story_video(clip_plan(), 10.0);
  EXPECT_EQ(plan.card_frames, 20);
  EXPECT_EQ(plan.count(), 121);
  EXPECT_EQ(plan.part(0), StoryPart::kTitle);
  EXPECT_EQ(plan.part(19), StoryPart::kTitle);
  EXPECT_EQ(plan.part(20), StoryPart::kClip);
  EXPECT_EQ(plan.part(100), StoryPart::kClip);
  EXPECT_EQ(plan.part(101), StoryPart::kEnd);
  EXPECT_EQ(plan.time(0), 1.0);
  EXPECT_EQ(plan.time(20), 1.0);
  EXPECT_EQ(plan.time(21), 1.5);
  EXPECT_EQ(plan.time(120), 41.0);
  EXPECT_EQ(plan.first_frame_at(4.0), 26);   // t = 4 is clip frame 6
  EXPECT_EQ(plan.first_frame_at(4.1), 27);   // the next frame at or after it
  EXPECT_EQ(plan.first_frame_at(-5.0), 20);  // before the clip: its first frame
  EXPECT_EQ(plan.first_frame_at(50.0), 101);
}

TEST(StoryVideo, CuesComeFromTheTraceInVideoTime) {
  const Fixture& f = fixture();
  const StoryVideoPlan plan = plan_story_video(clip_plan(), 10.0);
  const std::vector<StoryCue> cues = story_cues(
      plan, story_captions(f.story, f.timeline.header(), NodeNames(f.timeline.header().network)));
  // The departure (t = 0) is on screen from the clip's first frame; then every event in
  // (1, 41]: blocked 4, 17, 30; reroutes 12, 25, 38. The last lasts to the end card.
  ASSERT_EQ(cues.size(), 7u);
  EXPECT_EQ(cues[0].first_frame, 20);
  EXPECT_EQ(cues[0].end_frame, 26);
  EXPECT_EQ(cues[1].text, "t = 4.0 s  blocked at 2");
  EXPECT_EQ(cues[5].text, "t = 30.0 s  blocked at 2 (2nd time)");
  EXPECT_EQ(cues[5].first_frame, 20 + 58);
  EXPECT_EQ(cues[6].end_frame, 101);
  const std::string vtt = webvtt_text(plan, cues);
  const std::string want =
      "WEBVTT\n"
      "\n1\n00:00:02.000 --> 00:00:02.600\nt = 0.0 s  departs from 0 for 3\n"
      "\n2\n00:00:02.600 --> 00:00:04.200\nt = 4.0 s  blocked at 2\n"
      "\n3\n00:00:04.200 --> 00:00:05.200\nt = 12.0 s  backs off to 1, new route excludes {2}\n"
      "\n4\n00:00:05.200 --> 00:00:06.800\nt = 17.0 s  blocked at 4\n"
      "\n5\n00:00:06.800 --> 00:00:07.800\nt = 25.0 s  backs off to 1, new route excludes {4}\n"
      "\n6\n00:00:07.800 --> 00:00:09.400\nt = 30.0 s  blocked at 2 (2nd time)\n"
      "\n7\n00:00:09.400 --> 00:00:10.100\nt = 38.0 s  backs off to 1, new route excludes {2}\n";
  EXPECT_EQ(vtt, want);
}

TEST(StoryVideo, CueTimesRoundUpToTheFrameAndEscapeMarkup) {
  StoryVideoPlan plan = plan_story_video(clip_plan(), 30.0);
  EXPECT_EQ(plan.card_frames, 60);
  EXPECT_EQ(webvtt_timestamp(plan, 61), "00:00:02.034");  // frame 61 starts at 2.0333 s
  EXPECT_EQ(webvtt_timestamp(plan, 30 * 3725), "01:02:05.000");
  const std::string vtt = webvtt_text(plan, {{61, 70, "a < b & c", "position:25%"}});
  EXPECT_EQ(vtt, "WEBVTT\n\n1\n00:00:02.034 --> 00:00:02.334 position:25%\na &lt; b &amp; c\n");
}

class StoryFrames : public ::testing::Test {
 protected:
  static std::unique_ptr<SequenceFrameRenderer> renderer(const FrameSequenceOptions& o) {
    std::unique_ptr<SequenceFrameRenderer> r;
    const Status s = SequenceFrameRenderer::create(fixture().timeline, fixture().fonts, o, &r);
    EXPECT_TRUE(s.ok()) << s.message();
    return r;
  }
};

TEST_F(StoryFrames, TitleCardCaptionedFrameAndEndCardMatchTheirGoldens) {
  std::unique_ptr<SequenceFrameRenderer> r = renderer(story_options());
  ASSERT_TRUE(r);
  RgbaImage image;
  ASSERT_TRUE(r->render_card(StoryCard::kTitle, &image).ok());
  EXPECT_TRUE(testing::matches_golden(image, "frames/story_title_gl"));
  // Blocked at A for the 2nd time, 1 s ago: the flash, the caption, "loop cycle 1".
  ASSERT_TRUE(r->render_at(31.0, &image).ok());
  EXPECT_TRUE(testing::matches_golden(image, "frames/story_t31_gl"));
  ASSERT_TRUE(r->render_card(StoryCard::kEnd, &image).ok());
  EXPECT_TRUE(testing::matches_golden(image, "frames/story_end_gl"));
}

TEST_F(StoryFrames, TheFollowedVehicleIsWhereTheCameraPutsItInItsColourTheOthersGrey) {
  for (const bool colour_all : {false, true}) {
    const FrameSequenceOptions o = story_options(colour_all);
    std::unique_ptr<SequenceFrameRenderer> r = renderer(o);
    ASSERT_TRUE(r);
    RgbaImage image;
    ASSERT_TRUE(r->render_at(2.5, &image).ok());  // both on their way to A, 1 s apart
    const Scene& scene = r->builder().scene();
    const Camera& camera = r->builder().camera();
    const auto colour_at = [&](int id) {
      for (const SceneVehicle& v : scene.vehicles) {
        if (v.id != id) continue;
        const Point p = camera.to_page(v.x, v.y);
        const uint8_t* px = image.at(static_cast<int>(p.x), static_cast<int>(p.y));
        return Color{px[0], px[1], px[2], px[3]};
      }
      ADD_FAILURE() << "vehicle " << id << " is not on the road";
      return Color{};
    };
    const auto near = [](Color a, Color b) {
      return std::abs(a.r - b.r) <= 12 && std::abs(a.g - b.g) <= 12 && std::abs(a.b - b.b) <= 12;
    };
    const Color followed = colour_at(0), other = colour_at(1);
    const Color want = colour_all ? vehicle_color(0) : kHighlightColors[0];
    EXPECT_TRUE(near(followed, want))
        << int{followed.r} << "," << int{followed.g} << "," << int{followed.b};
    const Color other_want = colour_all ? vehicle_color(1) : SceneStyle().muted_vehicle;
    EXPECT_TRUE(near(other, other_want))
        << colour_all << ": " << int{other.r} << "," << int{other.g} << "," << int{other.b};
    // The camera follows it: it is at the map's centre.
    const Rect& map = camera.viewport();
    for (const SceneVehicle& v : scene.vehicles) {
      if (v.id != 0) continue;
      const Point p = camera.to_page(v.x, v.y);
      EXPECT_NEAR(p.x, map.x + 0.5 * map.width, 1e-6);
      EXPECT_NEAR(p.y, map.y + 0.5 * map.height, 1e-6);
    }
  }
}

TEST_F(StoryFrames, TheStoryLayerFollowsTheTrace) {
  const FrameSequenceOptions o = story_options();
  const FrameStory& s = *o.frame.story;
  EXPECT_EQ(story_cycle_at(s, 29.0), 0);
  EXPECT_EQ(story_cycle_at(s, 30.0), 1);  // back at A: the loop closes
  EXPECT_EQ(story_cycle_at(s, 56.0), 2);
  ASSERT_NE(story_caption_at(s, 31.0), nullptr);
  EXPECT_EQ(story_caption_at(s, 31.0)->text, "t = 30.0 s  blocked at 2 (2nd time)");
  EXPECT_EQ(story_caption_at(s, -1.0), nullptr);
  ASSERT_EQ(s.obstacle_labels.size(), 2u);
  EXPECT_EQ(s.obstacle_labels[0].second, "2");
  EXPECT_EQ(s.obstacle_labels[1].second, "4");
  EXPECT_EQ(s.end_card.title, "Vehicle 0 still looping at t = 90 s after 3 cycles");
}

TEST_F(StoryFrames, WithoutAStoryTheFrameIsTheSameAsBefore) {
  FrameSequenceOptions plain = story_options();
  plain.frame.story = nullptr;
  FrameSequenceOptions again = plain;
  std::unique_ptr<SequenceFrameRenderer> a = renderer(plain), b = renderer(again);
  RgbaImage x, y;
  ASSERT_TRUE(a->render_at(31.0, &x).ok());
  ASSERT_TRUE(b->render_at(31.0, &y).ok());
  EXPECT_TRUE(x == y);
  std::unique_ptr<SequenceFrameRenderer> s = renderer(story_options());
  RgbaImage z;
  ASSERT_TRUE(s->render_at(31.0, &z).ok());
  EXPECT_FALSE(x == z);
}

}  // namespace
}  // namespace loopscope

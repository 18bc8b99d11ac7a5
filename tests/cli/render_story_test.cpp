// The loop video that tells its story, as a user makes it: `render loop TRACE` of the loop
// fixture writes the MP4 with its title and end cards, the WebVTT subtitles beside it (one
// cue a captioned event, accepted by Chromium as the video's <track>), the frame manifest
// (which `render check` draws again: the golden manifest of this clip fails CI on any change
// of a frame) and a poster.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/video/video_decoder.h"
#include "sim/base/sha256.h"
#include "tests/cli/cli_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::run_loopscope;

const testing::ScratchDir scratch("loopscope_cli_story_");

const std::string kTrace = std::string(LOOPSCOPE_TEST_DATA) + "/traces/render_loop.jsonl";
// 10 frames a video second, 10 sim seconds a second: the fixture's first two loop cycles
// (about 35 sim seconds) in 3.5 s, between 2 s cards.
const std::string kClip = " --size 320x180 --fps 10 --speed 10 --threads 2 --quiet";

struct Cue {
  double start = 0, end = 0;
  std::string text;
};

double vtt_seconds(const std::string& s) {
  return std::stoi(s.substr(0, 2)) * 3600.0 + std::stoi(s.substr(3, 2)) * 60.0 +
         std::stod(s.substr(6));
}

// A WebVTT parser strict enough for ours: the signature, then blocks of id, timing, text.
std::vector<Cue> parse_vtt(const std::string& text, std::string* error) {
  std::vector<Cue> cues;
  if (text.rfind("WEBVTT\n", 0) != 0) {
    *error = "no WEBVTT signature";
    return cues;
  }
  const std::regex timing(R"((\d\d:\d\d:\d\d\.\d\d\d) --> (\d\d:\d\d:\d\d\.\d\d\d)( .*)?)");
  std::vector<std::string> lines;
  std::string line;
  for (char c : text) {
    if (c == '\n') {
      lines.push_back(line);
      line.clear();
    } else {
      line += c;
    }
  }
  for (size_t k = 1; k < lines.size(); ++k) {
    std::smatch m;
    if (!std::regex_match(lines[k], m, timing)) continue;
    Cue cue{vtt_seconds(m[1]), vtt_seconds(m[2]), k + 1 < lines.size() ? lines[k + 1] : ""};
    if (cue.end <= cue.start) *error = "a cue ends before it starts: " + lines[k];
    cues.push_back(cue);
  }
  return cues;
}

struct StoryClip {
  fs::path mp4;
  std::string out;
  nlohmann::json manifest;
  std::vector<Cue> cues;
};

const StoryClip& story_clip() {
  static const StoryClip* clip = [] {
    auto* c = new StoryClip();
    c->mp4 = scratch.fresh("story") / "clip.mp4";
    fs::create_directories(c->mp4.parent_path());
    const auto r = run_loopscope("render loop " + kTrace + " -o " + c->mp4.string() + kClip);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    c->out = r.out;
    c->manifest =
        nlohmann::json::parse(testing::slurp(c->mp4.string() + ".frames.json"), nullptr, false);
    std::string error;
    c->cues = parse_vtt(testing::slurp(c->mp4.string() + ".vtt"), &error);
    EXPECT_EQ(error, "");
    return c;
  }();
  return *clip;
}

TEST(RenderStory, TheClipHasCardsSubtitlesAManifestAndAPoster) {
  const StoryClip& c = story_clip();
  ASSERT_TRUE(c.manifest.is_object()) << c.out;
  const int count = c.manifest["count"].get<int>();
  int title = 0, clip = 0, end = 0;
  for (const auto& f : c.manifest["frames"]) {
    const std::string part = f["part"].get<std::string>();
    title += part == "title";
    clip += part == "clip";
    end += part == "end";
  }
  EXPECT_EQ(title, 20);  // 2 s at 10 fps
  EXPECT_EQ(end, 20);
  EXPECT_EQ(title + clip + end, count);
  EXPECT_NE(c.out.find(", " + std::to_string(clip) + " frames,"), std::string::npos) << c.out;
  VideoInfo info;
  ASSERT_TRUE(decode_video(c.mp4.string(), &info).ok());
  EXPECT_EQ(info.frames, count);
  EXPECT_NEAR(info.duration_s, count / 10.0, 1e-6);
  EXPECT_TRUE(fs::exists(c.mp4.string() + ".poster.png"));

  // One cue a captioned event of the followed vehicle the clip shows: each of its events
  // after the clip's first frame, and the one on screen when it starts.
  const double from = c.manifest["frames"][title]["t"].get<double>();
  const double last = c.manifest["frames"][title + clip - 1]["t"].get<double>();
  const int vehicle = std::stoi(c.out.substr(c.out.find("loop: vehicle ") + 14));
  const auto events =
      run_loopscope("replay events " + kTrace + " --json --vehicle " + std::to_string(vehicle));
  int told = 0, before = 0;
  std::string line;
  for (std::istringstream in(events.out); std::getline(in, line);) {
    const nlohmann::json e = nlohmann::json::parse(line);
    const std::string type = e["type"];
    const bool captioned = type == "depart" || type == "blocked" || type == "reroute" ||
                           type == "finish" || (type == "unblocked" && e["reason"] != "rerouted");
    if (!captioned) continue;
    const double t = e["t"].get<double>();
    if (t <= from) before = 1;
    if (t > from && t <= last) ++told;
  }
  ASSERT_EQ(static_cast<int>(c.cues.size()), told + before);
  EXPECT_NE(c.out.find("wrote " + c.mp4.string() + ".vtt: " + std::to_string(c.cues.size()) +
                       " captions"),
            std::string::npos)
      << c.out;
  // In video time: the first cue starts with the clip, after the title card; the last ends
  // where the end card begins.
  EXPECT_DOUBLE_EQ(c.cues.front().start, 2.0);
  EXPECT_DOUBLE_EQ(c.cues.back().end, (title + clip) / 10.0);
  for (size_t k = 1; k < c.cues.size(); ++k) EXPECT_DOUBLE_EQ(c.cues[k].start, c.cues[k - 1].end);
  EXPECT_NE(c.cues[1].text.find("blocked at 2"), std::string::npos) << c.cues[1].text;
}

TEST(RenderStory, ChromiumAcceptsTheSubtitlesAsATrackOfTheVideo) {
  if (!fs::exists("/usr/bin/chromium")) {
    GTEST_SKIP() << "no /usr/bin/chromium: scripts/install-deps.sh installs Debian's chromium";
  }
  const StoryClip& c = story_clip();
  const fs::path page = c.mp4.parent_path() / "track.html";
  std::ofstream(page) << "<!DOCTYPE html><html><head><link rel=\"icon\" href=\"data:,\"></head>"
                         "<body><video src=\"clip.mp4\" preload=\"metadata\"><track kind=\""
                         "captions\" src=\"clip.mp4.vtt\" srclang=\"en\" default></video>"
                         "</body></html>";
  const auto r = testing::run_command("/usr/bin/python3 " + std::string(LOOPSCOPE_TEST_SOURCE) +
                                      "/cli/browser_check.py " + page.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_TRUE(j.is_object()) << r.out;
  ASSERT_EQ(j["tracks"].size(), 1u) << r.out;
  EXPECT_EQ(j["tracks"][0]["state"], 2) << "the track loaded: " << r.out;
  EXPECT_EQ(j["tracks"][0]["cues"].get<size_t>(), c.cues.size()) << r.out;
  ASSERT_EQ(j["videos"].size(), 1u);
  EXPECT_EQ(j["videos"][0]["width"], 320);
  EXPECT_EQ(j["videos"][0]["height"], 180);
  EXPECT_NEAR(j["videos"][0]["duration"].get<double>(), c.manifest["count"].get<int>() / 10.0,
              1e-3);
  EXPECT_TRUE(j["console"].empty()) << r.out;
  std::cout << "chromium: " << j["elapsed_s"] << " s\n";
}

TEST(RenderStory, RenderCheckDrawsTheFramesAgainAndNamesTheFirstThatDiffers) {
  const StoryClip& c = story_clip();
  const std::string manifest = c.mp4.string() + ".frames.json";
  auto r = run_loopscope("render check " + manifest);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("all " + std::to_string(c.manifest["count"].get<int>()) + " frames match"),
            std::string::npos)
      << r.out;

  const auto tampered = [&](const std::string& name,
                            const std::function<void(nlohmann::json*)>& f) {
    nlohmann::json j = c.manifest;
    f(&j);
    const fs::path p = c.mp4.parent_path() / name;
    std::ofstream(p) << j.dump(2);
    return p.string();
  };
  const std::string one = tampered("one.frames.json", [](nlohmann::json* j) {
    (*j)["frames"][25]["sha256"] = std::string(64, '0');
  });
  r = run_loopscope("render check " + one);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("frame 25 ("), std::string::npos) << r.err;
  const fs::path diff = c.mp4.parent_path() / "one.frames.frame_00025.diff.png";
  EXPECT_TRUE(fs::exists(diff)) << r.err;
  EXPECT_NE(r.err.find(diff.string()), std::string::npos) << r.err;

  const std::string other =
      tampered("other.frames.json", [](nlohmann::json* j) { (*j)["loopscope"] = "9.9.9"; });
  r = run_loopscope("render check " + other);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("made by loopscope 9.9.9, this is loopscope"), std::string::npos) << r.err;

  const std::string bad = tampered(
      "bad.frames.json", [](nlohmann::json* j) { (*j)["frames"][3]["sha256"] = "not a hash"; });
  r = run_loopscope("render check " + bad);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("frames[3].sha256: must be 64 hex digits"), std::string::npos) << r.err;

  const std::string moved = tampered("moved.frames.json", [](nlohmann::json* j) {
    (*j)["source"]["trace_sha256"] = std::string(64, 'a');
  });
  r = run_loopscope("render check " + moved);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("is not the one drawn"), std::string::npos) << r.err;
}

// The frames of a short loop clip, pinned: a renderer change that alters any frame of a video
// fails here. UPDATE_GOLDEN=1 rewrites the file, on purpose only.
TEST(RenderStory, TheClipsFramesMatchTheGoldenManifest) {
  const StoryClip& c = story_clip();
  const std::string golden =
      std::string(LOOPSCOPE_TEST_SOURCE) + "/golden/frames/render_loop_clip.frames.json";
  if (std::getenv("UPDATE_GOLDEN")) {
    fs::copy_file(c.mp4.string() + ".frames.json", golden, fs::copy_options::overwrite_existing);
    GTEST_SKIP() << "rewrote " << golden;
  }
  const nlohmann::json want = nlohmann::json::parse(testing::slurp(golden), nullptr, false);
  ASSERT_TRUE(want.is_object()) << "missing " << golden << ": UPDATE_GOLDEN=1 makes it";
  for (const char* key : {"command", "width", "height", "fps", "count"}) {
    EXPECT_EQ(c.manifest[key], want[key]) << key;
  }
  // The options, but the trace's path: it is written relative to the manifest, so it depends
  // on where the checkout and the build folder are. Its checksum (below) is what pins it.
  nlohmann::json got_options = c.manifest["options"], want_options = want["options"];
  EXPECT_EQ(fs::path(got_options["trace"].get<std::string>()).filename(),
            fs::path(want_options["trace"].get<std::string>()).filename());
  got_options.erase("trace");
  want_options.erase("trace");
  EXPECT_EQ(got_options, want_options);
  EXPECT_EQ(c.manifest["source"]["trace_sha256"], want["source"]["trace_sha256"]);
  ASSERT_EQ(c.manifest["frames"].size(), want["frames"].size());
  for (size_t k = 0; k < want["frames"].size(); ++k) {
    EXPECT_EQ(c.manifest["frames"][k], want["frames"][k])
        << "frame " << k << " changed: `render check` on a manifest written before the change "
        << "writes its expected | actual | difference PNG";
  }
}

TEST(RenderStory, AFreshRunRecordsTheTraceItsRunWouldWrite) {
  const fs::path dir = scratch.fresh("fresh");
  fs::create_directories(dir);
  const std::string mp4 = (dir / "c4.mp4").string(), trace = (dir / "c4.jsonl").string();
  auto r = run_loopscope("render loop --seed 1 --plain -o " + mp4 +
                         " --size 160x90 --fps 4 --speed 40 --threads 2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(mp4 + ".vtt")) << "--plain writes no subtitles";
  r = run_loopscope("run --config 4 --seed 1 --trace " + trace);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Sha256Digest d;
  ASSERT_TRUE(sha256_file(trace, &d).ok());
  const nlohmann::json m = nlohmann::json::parse(testing::slurp(mp4 + ".frames.json"));
  EXPECT_EQ(m["source"]["trace_sha256"], sha256_hex(d));
  r = run_loopscope("render check " + mp4 + ".frames.json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(RenderStory, RenderVideoFollowingAVehicleTellsItsStoryAndRenderFramesIsChecked) {
  const fs::path dir = scratch.fresh("video");
  fs::create_directories(dir);
  const std::string story = (dir / "story.mp4").string(), plain = (dir / "plain.mp4").string();
  const std::string args = " --size 160x90 --fps 5 --speed 10 --to 30 --follow 1 --quiet";
  auto r = run_loopscope("render video " + kTrace + " -o " + story + args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(story + ".vtt"));
  r = run_loopscope("render video " + kTrace + " -o " + plain + args + " --plain");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(plain + ".vtt"));
  VideoInfo a, b;
  ASSERT_TRUE(decode_video(story, &a).ok());
  ASSERT_TRUE(decode_video(plain, &b).ok());
  EXPECT_EQ(a.frames, b.frames + 20);  // the cards: 2 s each at 5 fps
  r = run_loopscope("render check " + story + ".frames.json");
  EXPECT_EQ(r.exit_code, 0) << r.err;

  const std::string frames = (dir / "pngs").string();
  r = run_loopscope("render frames " + kTrace + " -o " + frames +
                    " --size 97x55 --fps 2 --speed 5 --to 10 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_loopscope("render check " + frames + ".frames.json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace loopscope

// Frame manifests (<output>.frames.json): the text reads back as written, and what is not a
// manifest of this format is refused naming the field.
#include "render/frames/frame_manifest.h"

#include <gtest/gtest.h>

#include <string>

namespace loopscope {
namespace {

FrameManifest sample() {
  FrameManifest m;
  m.loopscope_version = "0.1.0";
  m.command = "render loop";
  m.output = "loop.mp4";
  m.source_json = R"({"trace":"traces/config4.jsonl","trace_sha256":"ab"})";
  m.options_json = R"({"fps":30.0,"size":"1280x720"})";
  m.width = 1280;
  m.height = 720;
  m.fps = 30;
  for (int i = 0; i < 3; ++i) {
    FrameRecord f;
    f.index = i;
    f.t = 3.1391129813931844 + i / 6.0;
    f.part = i == 0 ? "title" : "clip";
    f.sha256[0] = static_cast<uint8_t>(i);
    f.sha256[31] = 0xff;
    m.frames.push_back(f);
  }
  return m;
}

TEST(FrameManifest, ReadsBackAsWritten) {
  const FrameManifest m = sample();
  const std::string text = frame_manifest_json(m);
  EXPECT_NE(text.find("\"format\": \"loopscope-frames\""), std::string::npos);
  EXPECT_NE(text.find("\n    {\"index\": 1, \"t\": 3.305779648059851, \"part\": \"clip\""),
            std::string::npos)
      << text;
  FrameManifest back;
  const Status s = parse_frame_manifest(text, "m.json", &back);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(back.command, m.command);
  EXPECT_EQ(back.output, m.output);
  EXPECT_EQ(back.source_json, m.source_json);
  EXPECT_EQ(back.options_json, m.options_json);
  EXPECT_EQ(back.width, 1280);
  EXPECT_EQ(back.fps, 30.0);
  EXPECT_EQ(back.frames, m.frames);  // times to the last bit, digests byte for byte
  EXPECT_EQ(frame_manifest_json(back), text);
}

TEST(FrameManifest, PathBesideTheOutput) {
  EXPECT_EQ(frame_manifest_path("out/loop.mp4"), "out/loop.mp4.frames.json");
  EXPECT_EQ(frame_manifest_path("frames/"), "frames.frames.json");
  EXPECT_EQ(frame_manifest_path("frames//"), "frames.frames.json");
}

TEST(FrameManifest, RefusesWhatIsNotOneNamingTheField) {
  const std::string good = frame_manifest_json(sample());
  struct Case {
    std::string from, to, expect;
  };
  const Case cases[] = {
      {"\"format\": \"loopscope-frames\"", "\"format\": \"loopscope-sweep\"", "m.json: format: "},
      {"\"version\": 1", "\"version\": 2", "m.json: version: this loopscope reads version 1"},
      {"\"sha256\": \"00", "\"sha256\": \"zz", "m.json: frames[0].sha256: must be 64 hex digits"},
      {"ff\"}", "f\"}", "must be 64 hex digits"},
      {"\"index\": 1,", "\"index\": 7,", "m.json: frames[1].index: must be 1"},
      {"\"part\": \"title\"", "\"part\": \"intro\"", "frames[0].part: must be frame, title"},
      {"\"count\": 3", "\"count\": 4", "m.json: count: must be the number of frames listed (3)"},
      {"\"width\": 1280", "\"width\": -1", "m.json: width:"},
      {"\"source\": {", "\"source\": [{", "m.json: "},
  };
  for (const Case& c : cases) {
    std::string text = good;
    const size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    FrameManifest m;
    const Status s = parse_frame_manifest(text, "m.json", &m);
    EXPECT_EQ(s.kind(), StatusKind::kCorrupt) << c.to;
    EXPECT_NE(s.message().find(c.expect), std::string::npos) << s.message();
  }
  FrameManifest m;
  EXPECT_NE(parse_frame_manifest("[1, 2]", "m.json", &m).message().find("not a JSON object"),
            std::string::npos);
}

TEST(FrameManifest, DigestIsOfTheRgbaBytes) {
  RgbaImage image(2, 1);
  image.pixels = {1, 2, 3, 4, 5, 6, 7, 8};
  Sha256 h;
  const uint8_t bytes[] = {1, 2, 3, 4, 5, 6, 7, 8};
  h.update(bytes, sizeof bytes);
  EXPECT_EQ(rgba_digest(image), h.finish());
}

}  // namespace
}  // namespace loopscope

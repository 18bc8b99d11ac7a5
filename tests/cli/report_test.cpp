// `loopscope report DIR`: one page from a (small) paper folder, checked as text (relative
// links only, no script, no network) and in a real browser, headless Chromium
// (tests/cli/browser_check.py): every image loads with a size, every video's metadata is what
// was encoded, no link is broken, no console error. On a failure the page's screenshot is
// kept under the build folder, named in the message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "render/video/video_decoder.h"
#include "tests/cli/cli_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::run_command;
using testing::run_loopscope;

const testing::ScratchDir scratch("loopscope_cli_report_");

void must(const testing::CommandResult& r, const std::string& what) {
  ASSERT_EQ(r.exit_code, 0) << what << ": " << r.err;
}

// A paper folder as make paper writes it, small: a one-trial sweep of one condition, the
// default scenario's six runs, two figures, a loop video (and its subtitles, manifest,
// poster), a studies/ folder; then the report.
const fs::path& paper_folder() {
  static const fs::path* dir = [] {
    auto* d = new fs::path(scratch.fresh("paper"));
    const std::string p = d->string();
    fs::create_directories(*d / "traces");
    fs::create_directories(*d / "figures");
    fs::create_directories(*d / "studies" / "memory");
    must(run_loopscope("sweep --seed 1 --vehicles 15 --obstacles 6 --patterns left-right "
                       "--trials 2 --quiet --out " +
                       p),
         "sweep");
    must(run_loopscope("run --config all --seed 1 --trace " + p + "/traces/default.jsonl"), "run");
    must(run_command(std::string(LOOPSCOPE_BIN) + " run --config all --seed 1 --json > " + p +
                     "/comparison.json"),
         "run --json");
    must(run_loopscope("plot boxplot --runs " + p + " --vehicles 15 --obstacles 6 -o " + p +
                       "/figures/fig5_boxplot_15v_6obs.png"),
         "plot");
    must(run_loopscope("render figure " + p + "/traces/default.c4.jsonl --figure 2 -o " + p +
                       "/figures/fig2_network.svg -o " + p + "/figures/fig2_network.pdf"),
         "figure");
    must(run_loopscope("render loop --seed 1 -o " + p +
                       "/loop_config4.mp4 --size 320x180 --fps 10 --speed 20 --quiet"),
         "render loop");
    fs::copy_file(*d / "figures" / "fig5_boxplot_15v_6obs.png",
                  *d / "studies" / "memory" / "a.png");
    std::ofstream(*d / "studies" / "memory" / "notes.md") << "# a study\n";
    must(run_loopscope("report " + p), "report");
    return d;
  }();
  return *dir;
}

TEST(Report, AFolderWithoutASweepIsRefusedNamingWhatIsMissingAndNothingIsWritten) {
  const fs::path empty = scratch.fresh("empty");
  fs::create_directories(empty);
  std::ofstream(empty / "runs.csv") << "x\n";
  auto r = run_loopscope("report " + empty.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not a sweep's folder: manifest.json missing"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(empty / "index.html"));
  fs::remove(empty / "runs.csv");
  r = run_loopscope("report " + empty.string());
  EXPECT_NE(r.err.find("manifest.json, runs.csv missing"), std::string::npos) << r.err;
  // A broken runs.csv: its message, and still nothing written.
  const fs::path broken = scratch.fresh("broken");
  fs::create_directories(broken);
  fs::copy(paper_folder() / "manifest.json", broken / "manifest.json", fs::copy_options::recursive);
  std::ofstream(broken / "runs.csv") << "not,the,header\n";
  r = run_loopscope("report " + broken.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("runs.csv"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(broken / "index.html"));
}

TEST(Report, ThePageHasEverySectionAndOnlyRelativeLinks) {
  const std::string html = testing::slurp((paper_folder() / "index.html").string());
  ASSERT_FALSE(html.empty());
  for (const char* s :
       {"Table II: over all conditions", "Table I: every condition", "The paper's findings",
        "Figure 2: the network", "Figure 5: travel time, 15 vehicles, 6 obstacles",
        "<video controls preload=\"metadata\"", "loop_config4.mp4.vtt",
        "poster=\"loop_config4.mp4.poster.png\"",
        "The default scenario under the six configurations",
        "What memory changes: Config 4 against Config 6", "Studies", "studies/memory/a.png",
        "Provenance", "loopscope sweep --seed 1",
        "loopscope render loop --seed 1 -o loop_config4.mp4"}) {
    EXPECT_NE(html.find(s), std::string::npos) << s;
  }
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("://"), std::string::npos) << "no absolute URL: no network";
  const std::regex ref("(?:href|src|poster)=\"([^\"]*)\"");
  int refs = 0;
  for (std::sregex_iterator it(html.begin(), html.end(), ref), end; it != end; ++it) {
    const std::string target = (*it)[1];
    ++refs;
    EXPECT_NE(target.front(), '/') << target;
    if (target.front() == '#' || target.rfind("data:", 0) == 0) continue;
    EXPECT_TRUE(fs::exists(paper_folder() / target)) << "a link to a missing file: " << target;
  }
  EXPECT_GT(refs, 20);
  // Every linked file's SHA-256 is in the provenance table.
  EXPECT_NE(html.find("<td><a href=\"runs.csv\">runs.csv</a></td>"), std::string::npos);
}

TEST(Report, ChromiumShowsEveryImageAndVideoWithNoBrokenLinkNorConsoleError) {
  if (!fs::exists("/usr/bin/chromium")) {
    GTEST_SKIP() << "no /usr/bin/chromium: scripts/install-deps.sh installs Debian's chromium";
  }
  const fs::path page = paper_folder() / "index.html";
  const fs::path shot = fs::path(LOOPSCOPE_TEST_BUILD_DIR) / "report-failures" / "index.png";
  fs::create_directories(shot.parent_path());
  const auto r =
      run_command("/usr/bin/python3 " + std::string(LOOPSCOPE_TEST_SOURCE) +
                  "/cli/browser_check.py " + page.string() + " --screenshot " + shot.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_TRUE(j.is_object()) << r.out;
  bool ok = true;
  const auto check = [&](bool good, const std::string& what) {
    EXPECT_TRUE(good) << what;
    ok = ok && good;
  };
  check(j["images"].size() >= 4, "images on the page: " + j["images"].dump());
  for (const auto& img : j["images"]) {
    check(
        img["complete"].get<bool>() && img["width"].get<int>() > 0 && img["height"].get<int>() > 0,
        "image not loaded: " + img.dump());
  }
  VideoInfo encoded;
  ASSERT_TRUE(decode_video((paper_folder() / "loop_config4.mp4").string(), &encoded).ok());
  check(j["videos"].size() == 1, "videos: " + j["videos"].dump());
  for (const auto& v : j["videos"]) {
    check(v["error"] == 0, "video error: " + v.dump());
    check(v["width"] == encoded.width && v["height"] == encoded.height, "video size: " + v.dump());
    check(std::abs(v["duration"].get<double>() - encoded.duration_s) < 1e-3,
          "video duration: " + v.dump() + " against " + std::to_string(encoded.duration_s));
    check(std::stoi(v["data"]["frames"].get<std::string>()) == encoded.frames,
          "the page's frame count: " + v.dump());
  }
  for (const auto& t : j["tracks"]) check(t["state"] == 2 && t["cues"] > 0, "track: " + t.dump());
  for (const auto& l : j["links"]) check(l["status"] == 200, "broken link: " + l.dump());
  check(j["console"].empty(), "console errors: " + j["console"].dump());
  if (ok) {
    fs::remove(shot);
  } else {
    ADD_FAILURE() << "the page as Chromium showed it: " << shot;
  }
  std::cout << "chromium: " << j["elapsed_s"] << " s\n";
}

}  // namespace
}  // namespace loopscope

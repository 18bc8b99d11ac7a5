// `loopscope render frames` and `render figure` as a user runs them, with DISPLAY unset.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tests/cli/cli_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::run_loopscope;
using testing::slurp;

std::string trace(const std::string& name) {
  return std::string(LOOPSCOPE_TEST_DATA) + "/traces/" + name + ".jsonl";
}

const testing::ScratchDir scratch_dir("loopscope_render_cli_");

fs::path scratch(const std::string& name) { return scratch_dir.fresh(name); }

// Sets (or with nullptr unsets) an environment variable for the processes a test starts.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    value ? ::setenv(name, value, 1) : ::unsetenv(name);
  }
  ~ScopedEnv() { had_ ? ::setenv(name_, old_.c_str(), 1) : ::unsetenv(name_); }

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

const char* kSmall = " --from 10 --to 11 --fps 4 --speed 1 --size 97x55 ";

TEST(RenderFrames, WritesNumberedPngsWithoutADisplay) {
  ScopedEnv no_display("DISPLAY", nullptr);
  const fs::path out = scratch("frames");
  const auto r =
      run_loopscope("render frames " + trace("render_loop") + kSmall + "-o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote 5 frames"), std::string::npos) << r.out;
  for (int i = 0; i < 5; ++i) {
    const fs::path png = out / ("frame_0000" + std::to_string(i) + ".png");
    ASSERT_TRUE(fs::exists(png)) << png;
    EXPECT_EQ(slurp(png.string()).substr(1, 3), "PNG");
  }
  EXPECT_FALSE(fs::exists(out / "frame_00005.png"));
  EXPECT_EQ(r.err.find("frames 5/5"), std::string::npos) << "no progress line when not a terminal";
}

TEST(RenderFrames, AFolderWithFilesIsRefusedUnlessOverwriteWhichClearsOnlyFrames) {
  const fs::path out = scratch("refill");
  const std::string render = "render frames " + trace("render_loop") + " --fps 4 --speed 1 " +
                             "--size 97x55 --from 10 -o " + out.string();
  // An earlier run of 9 frames, and a file of the user's.
  ASSERT_EQ(run_loopscope(render + " --to 12").exit_code, 0);
  ASSERT_TRUE(fs::exists(out / "frame_00008.png"));
  std::ofstream(out / "notes.txt") << "mine";
  auto r = run_loopscope(render + " --to 11");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(out.string() + " is not empty (frame_00000.png, frame_00001.png, "
                                      "frame_00002.png, ... (10 in all)): an earlier run's frames "
                                      "would mix with these (--overwrite removes"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(out / "frame_00008.png")) << "nothing touched";
  r = run_loopscope(render + " --to 11 --overwrite");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote 5 frames"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out / "frame_00004.png"));
  EXPECT_FALSE(fs::exists(out / "frame_00005.png")) << "the earlier run's frames are gone";
  EXPECT_EQ(slurp((out / "notes.txt").string()), "mine");
}

TEST(RenderFrames, TheSameBytesOnAnyThreadCountBackendAside) {
  for (const char* backend : {"gl", "cairo"}) {
    std::string first;
    int run = 0;
    for (const auto& [threads, lp] :
         {std::pair{"1", "1"}, std::pair{"2", "2"}, std::pair{"2", ""}}) {
      ScopedEnv llvmpipe("LP_NUM_THREADS", *lp ? lp : nullptr);
      const fs::path out = scratch(std::string("det_") + backend + std::to_string(run++));
      const auto r =
          run_loopscope("render frames " + trace("render_grid") + kSmall + "--labels --backend " +
                        backend + " --threads " + threads + " -o " + out.string());
      ASSERT_EQ(r.exit_code, 0) << r.err;
      std::string all;
      for (int i = 0; i < 5; ++i)
        all += slurp((out / ("frame_0000" + std::to_string(i) + ".png")).string());
      ASSERT_FALSE(all.empty());
      if (first.empty()) {
        first = all;
      } else {
        EXPECT_TRUE(all == first) << backend << " with --threads " << threads
                                  << " LP_NUM_THREADS=" << lp;
      }
    }
  }
}

TEST(RenderFrames, UsageErrorsExitTwoAndSayWhatIsWrong) {
  const fs::path out = scratch("u");
  const std::string base = "render frames " + trace("render_loop") + " -o " + out.string();
  struct Case {
    std::string args, says;
  };
  for (const Case& c : {Case{" --size big", "--size 'big': expected WIDTHxHEIGHT"},
                        Case{" --size 20000x20000", "out of range"},
                        Case{" --from 30 --to 10", "time window is empty"},
                        Case{" --fps 0", "--fps must be a positive number"},
                        Case{" --backend vulkan", "--backend"}}) {
    const auto r = run_loopscope(base + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(out / "frame_00000.png"));
}

TEST(RenderFrames, RuntimeErrorsExitOneAndLeaveNoFrames) {
  {
    const fs::path out = scratch("empty");
    const auto r = run_loopscope("render frames " + trace("render_empty") + " -o " + out.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("render_empty.jsonl: the trace has no vehicles"), std::string::npos)
        << r.err;
  }
  {
    const auto r = run_loopscope("render frames " + trace("render_loop") + " --from 500 -o " +
                                 scratch("late").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("after the run's end"), std::string::npos) << r.err;
  }
  {
    ScopedEnv no_gl("LOOPSCOPE_GL", "none");
    const fs::path out = scratch("nogl");
    const auto r =
        run_loopscope("render frames " + trace("render_loop") + kSmall + "-o " + out.string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("OpenGL is not available"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--backend cairo"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out / "frame_00000.png"));
    const auto cairo = run_loopscope("render frames " + trace("render_loop") + kSmall +
                                     "--backend cairo -o " + out.string());
    EXPECT_EQ(cairo.exit_code, 0) << "Cairo needs no GL: " << cairo.err;
  }
  {
    const auto r = run_loopscope("render frames /nonexistent/t.jsonl -o " + scratch("x").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("/nonexistent/t.jsonl"), std::string::npos) << r.err;
  }
}

TEST(RenderFigure, WritesFigure4AsPngPdfAndSvg) {
  const fs::path dir = scratch("fig");
  fs::create_directories(dir);
  const auto r = run_loopscope("render figure " + trace("render_loop") +
                               " --figure 4 --dpi 72 -o " + (dir / "f4.png").string() + " -o " +
                               (dir / "f4.pdf").string() + " -o " + (dir / "f4.svg").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Figure 4: vehicle 0 1 at t ="), std::string::npos) << r.out;
  EXPECT_EQ(slurp((dir / "f4.png").string()).substr(1, 3), "PNG");
  EXPECT_EQ(slurp((dir / "f4.pdf").string()).substr(0, 4), "%PDF");
  EXPECT_NE(slurp((dir / "f4.svg").string()).find("<svg"), std::string::npos);
  const auto f2 = run_loopscope("render figure " + trace("render_grid") + " --figure 2 -o " +
                                (dir / "f2.svg").string());
  EXPECT_EQ(f2.exit_code, 0) << f2.err;
}

TEST(RenderFigure, ErrorsNameTheProblem) {
  const std::string out = (scratch("figerr") += ".png").string();
  auto r = run_loopscope("render figure " + trace("render_loop") + " --figure 3 -o " + out);
  EXPECT_EQ(r.exit_code, 2);
  r = run_loopscope("render figure " + trace("render_loop") + " --figure 4 -o figure.gif");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown figure format 'gif'"), std::string::npos) << r.err;
  r = run_loopscope("render figure " + trace("render_grid") + " --figure 4 -o " + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no routing loop"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = run_loopscope("render figure " + trace("render_loop") + " --figure 4 --times 1,2,3 -o " +
                    out);
  EXPECT_EQ(r.exit_code, 2);  // a flag's value: a usage error
  EXPECT_NE(r.err.find("six times"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace loopscope

// The drawing commands live in a module the binary loads only for them
// (cli/render_module.h): commands that draw nothing map nothing that draws; the module is
// found beside the binary or in ../lib/loopscope/ of a prefix, and its absence is a clear
// error that spares every other command; OSMesa is loaded only for --backend gl, and
// without it the Cairo paths still draw.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/cli/cli_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::run_command;
using testing::run_loopscope;

const testing::ScratchDir scratch("loopscope_render_module_");

std::string trace() { return std::string(LOOPSCOPE_TEST_DATA) + "/traces/render_loop.jsonl"; }
const std::string kSmall = " --from 10 --to 11 --fps 4 --speed 1 --size 96x54 --threads 1 ";

// The shared libraries a command's process loads, as the dynamic loader reports them.
std::string loaded_libraries(const std::string& env, const std::string& args) {
  const auto r = run_command("LD_DEBUG=libs " + env + " " + std::string(LOOPSCOPE_BIN) + " " +
                             args + " > /dev/null");
  EXPECT_EQ(r.exit_code, 0) << args << "\n"
                            << r.err.substr(r.err.size() > 2000 ? r.err.size() - 2000 : 0);
  return r.err;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(RenderModule, CommandsThatDrawNothingLoadNothingThatDraws) {
  const fs::path out = scratch.fresh("quiet");
  fs::create_directories(out);
  for (const std::string& args :
       std::vector<std::string>{"--version", "--help", "run --config 1 --vehicles 1",
                                "run --config 4 --vehicles 3 --trace " + (out / "t.jsonl").string(),
                                "replay info " + trace(), "network info"}) {
    const std::string libs = loaded_libraries("", args);
    ASSERT_TRUE(has(libs, "libstdc++")) << "LD_DEBUG reports what is loaded: " << args;
    for (const char* drawing : {"loopscope-render", "libOSMesa", "libLLVM", "libavcodec", "libx264",
                                "libcairo", "libfreetype", "libpng"}) {
      EXPECT_FALSE(has(libs, drawing)) << args << " loads " << drawing;
    }
  }
}

TEST(RenderModule, OnlyTheGlBackendLoadsOsMesa) {
  const fs::path out = scratch.fresh("lazy");
  const std::string frames = "render frames " + trace() + kSmall + "-o " + out.string();
  const std::string cairo = loaded_libraries("", frames + " --backend cairo");
  EXPECT_TRUE(has(cairo, "loopscope-render.so"));
  EXPECT_TRUE(has(cairo, "libcairo"));
  EXPECT_FALSE(has(cairo, "libOSMesa")) << "Cairo frames need no GL";
  EXPECT_FALSE(has(cairo, "libLLVM"));
  // Into a folder of its own: a frames folder that holds a run's frames is refused.
  const std::string gl_frames =
      "render frames " + trace() + kSmall + "-o " + scratch.fresh("lazy_gl").string();
  const std::string gl = loaded_libraries("", gl_frames + " --backend gl");
  EXPECT_TRUE(has(gl, "libOSMesa"));
}

TEST(RenderModule, HelpListsAndShowsEveryDrawingCommandInFull) {
  const auto top = run_loopscope("--help");
  ASSERT_EQ(top.exit_code, 0);
  for (const char* line : {"run ", "replay ", "sweep ", "merge ", "network ",
                           "plot                        Draw the paper's figures",
                           "render                      Draw frames, videos"}) {
    EXPECT_TRUE(has(top.out, line)) << line << "\n" << top.out;
  }
  const auto render = run_loopscope("render --help");
  ASSERT_EQ(render.exit_code, 0) << render.err;
  for (const char* sub : {"frames", "video", "figure", "loop"}) EXPECT_TRUE(has(render.out, sub));
  const auto frames = run_loopscope("render frames --help");
  ASSERT_EQ(frames.exit_code, 0) << frames.err;
  for (const char* option : {"--fps", "--speed", "--size", "--backend", "--follow", "--trail"}) {
    EXPECT_TRUE(has(frames.out, option)) << option;
  }
  const auto plot = run_loopscope("plot boxplot --help");
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  EXPECT_TRUE(has(plot.out, "--runs")) << plot.out;
  EXPECT_EQ(run_loopscope("render").exit_code, 2);  // a subcommand is required, as before
}

TEST(RenderModule, AMissingModuleIsAClearErrorAndSparesTheOtherCommands) {
  const std::string env = "LOOPSCOPE_RENDER_MODULE=/no/such/dir/loopscope-render.so ";
  const auto r = run_command(env + LOOPSCOPE_BIN + " render figure " + trace() + " --figure 4 -o " +
                             (scratch.root() / "f.png").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "loopscope render: the drawing module loopscope-render.so is missing (looked for "
            "/no/such/dir/loopscope-render.so; LOOPSCOPE_RENDER_MODULE may name it)\n");
  const auto run = run_command(env + LOOPSCOPE_BIN + " run --config 1 --vehicles 2");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  const auto help = run_command(env + LOOPSCOPE_BIN + " --help");
  EXPECT_TRUE(has(help.out, "render")) << "still listed";
}

TEST(RenderModule, ALibraryThatIsNotTheModuleIsRefused) {
  const std::string zlib = "/lib/x86_64-linux-gnu/libz.so.1";
  if (!fs::exists(zlib)) GTEST_SKIP() << zlib;
  const auto r =
      run_command("LOOPSCOPE_RENDER_MODULE=" + zlib + " " + LOOPSCOPE_BIN + " plot --help");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "loopscope plot: " + zlib +
                       " is not loopscope's drawing module (it has no loopscope_render_main)\n");
}

// An installed prefix, P/bin/loopscope and P/lib/loopscope/loopscope-render.so (and the
// assets in P/share/loopscope), and a binary copied alone.
TEST(RenderModule, FoundInLibLoopscopeOfAPrefixAndNamedWhereLookedWhenAbsent) {
  const fs::path prefix = scratch.fresh("prefix");
  fs::create_directories(prefix / "bin");
  fs::create_directories(prefix / "lib/loopscope");
  fs::create_directories(prefix / "share");
  fs::create_directory_symlink(LOOPSCOPE_ASSET_DIR, prefix / "share/loopscope");
  const fs::path bin = prefix / "bin/loopscope";
  const fs::path built_module = fs::path(LOOPSCOPE_BIN).parent_path() / "loopscope-render.so";
  fs::copy_file(LOOPSCOPE_BIN, bin);
  fs::copy_file(built_module, prefix / "lib/loopscope/loopscope-render.so");
  const auto ok = run_command(bin.string() + " render figure " + trace() + " --figure 2 -o " +
                              (prefix / "fig2.svg").string());
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(fs::exists(prefix / "fig2.svg"));

  fs::remove(prefix / "lib/loopscope/loopscope-render.so");
  const auto missing = run_command(bin.string() + " plot boxplot -o x.png");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(missing.err,
            "loopscope plot: the drawing module loopscope-render.so is missing "
            "(looked for " +
                (prefix / "bin/loopscope-render.so").string() + ", " +
                (prefix / "lib/loopscope/loopscope-render.so").string() +
                "; LOOPSCOPE_RENDER_MODULE may name it)\n");
  const auto run = run_command(bin.string() + " run --config 1 --vehicles 2");
  EXPECT_EQ(run.exit_code, 0) << "the binary alone runs what draws nothing: " << run.err;
}

// OSMesa that cannot be loaded (the real dlopen failure: a library name that is not
// installed): GL says so and names the way out; Cairo, figures and plots still draw.
TEST(RenderModule, WithoutOsMesaOnlyTheGlBackendFails) {
  const std::string no_osmesa = "LOOPSCOPE_OSMESA_LIBRARY=libOSMesa-not-installed.so.0 ";
  const auto in = [&](const std::string& args) {
    return run_command(no_osmesa + LOOPSCOPE_BIN + " " + args);
  };
  const fs::path out = scratch.fresh("no_osmesa");
  fs::create_directories(out);
  const std::string frames = "render frames " + trace() + kSmall + "-o " + out.string();
  const auto gl = in(frames + " --backend gl");
  EXPECT_EQ(gl.exit_code, 1);
  EXPECT_TRUE(has(gl.err,
                  "OpenGL is not available: cannot load OSMesa "
                  "(libOSMesa-not-installed.so.0: cannot open shared object file"))
      << gl.err;
  EXPECT_TRUE(has(gl.err, "use --backend cairo")) << gl.err;
  EXPECT_FALSE(fs::exists(out / "frame_00000.png"));

  const auto loop = in("render loop --size 320x180 --fps 10 --speed 20 --threads 2 --quiet -o " +
                       (out / "loop.mp4").string());
  EXPECT_EQ(loop.exit_code, 1);
  EXPECT_TRUE(has(loop.err, "cannot load OSMesa")) << loop.err;
  EXPECT_FALSE(fs::exists(out / "loop.mp4"));

  const auto cairo = in(frames + " --backend cairo");
  EXPECT_EQ(cairo.exit_code, 0) << cairo.err;
  EXPECT_TRUE(fs::exists(out / "frame_00004.png"));
  const auto video =
      in("render video " + trace() + kSmall + "--backend cairo -o " + (out / "v.mp4").string());
  EXPECT_EQ(video.exit_code, 0) << video.err;
  const auto figure =
      in("render figure " + trace() + " --figure 4 -o " + (out / "fig4.png").string());
  EXPECT_EQ(figure.exit_code, 0) << figure.err;
  const fs::path sweep = out / "sweep";
  ASSERT_EQ(in("sweep --vehicles 4 --obstacles 3 --patterns left-right --trials 1 --quiet --out " +
               sweep.string())
                .exit_code,
            0);
  const auto plot = in("plot boxplot --runs " + sweep.string() +
                       " --vehicles 4 --obstacles 3 --dpi 40 -o " + (out / "box.png").string());
  EXPECT_EQ(plot.exit_code, 0) << plot.err;
  EXPECT_TRUE(fs::exists(out / "box.png"));
}

}  // namespace
}  // namespace loopscope

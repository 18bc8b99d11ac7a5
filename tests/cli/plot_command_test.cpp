// `loopscope plot`, run as a user runs it: on a tiny sweep made by `loopscope sweep`.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>

#include "tests/cli/cli_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::run_loopscope;
using testing::slurp;

fs::path plot_scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("loopscope_plot_cli_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A sweep of 2 vehicle counts x 1 obstacle count x left-right x 2 trials x 6 configurations,
// made once for every test in this file.
const fs::path& tiny_sweep() {
  static const fs::path dir = [] {
    const fs::path d = plot_scratch("sweep");
    const auto r = run_loopscope(
        "sweep --vehicles 4,7 --obstacles 3 --patterns left-right "
        "--trials 2 --threads 2 --quiet --out " +
        d.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return d;
  }();
  return dir;
}

// A PNG's width and height from its IHDR chunk (big-endian at bytes 16..23).
bool png_size(const std::string& bytes, uint32_t* w, uint32_t* h) {
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return false;
  const auto be32 = [&](size_t at) {
    return (static_cast<uint32_t>(static_cast<unsigned char>(bytes[at])) << 24) |
           (static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
           (static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
           static_cast<uint32_t>(static_cast<unsigned char>(bytes[at + 3]));
  };
  *w = be32(16);
  *h = be32(20);
  return true;
}

TEST(PlotCommand, BoxplotPngAtTheAskedDpiAndByteIdenticalTwice) {
  const fs::path out = plot_scratch("box");
  const std::string args = "plot boxplot --runs " + tiny_sweep().string() +
                           " --vehicles 7 --obstacles 3 --pattern left-right --metric travel "
                           "--dpi 50 -o ";
  auto r = run_loopscope(args + (out / "a.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  uint32_t w = 0, h = 0;
  ASSERT_TRUE(png_size(slurp((out / "a.png").string()), &w, &h));
  EXPECT_EQ(w, 400u);  // 8 x 5 in at 50 dpi
  EXPECT_EQ(h, 250u);
  r = run_loopscope(args + (out / "b.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp((out / "a.png").string()), slurp((out / "b.png").string()));
  // Only the two figures: no temporary file left.
  int files = 0;
  for (const auto& e : fs::directory_iterator(out)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 2);
}

TEST(PlotCommand, LinesSvgAndPdfAndOtherMetrics) {
  const fs::path out = plot_scratch("lines");
  auto r = run_loopscope("plot lines --runs " + tiny_sweep().string() +
                         " --obstacles 3 --paper-order -o " + (out / "l.svg").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp((out / "l.svg").string()).find("<svg"), std::string::npos);
  r = run_loopscope("plot lines --runs " + tiny_sweep().string() +
                    " --obstacles 3 --vehicles 7 --metric wait --no-bands -o " +
                    (out / "l.pdf").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp((out / "l.pdf").string()).substr(0, 5), "%PDF-");
  r = run_loopscope("plot boxplot --runs " + tiny_sweep().string() +
                    " --vehicles 4 --obstacles 3 --metric recalculations --trial 1 "
                    "--configs 2,4,6 --width-px 300 -o " +
                    (out / "b.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  uint32_t w = 0, h = 0;
  ASSERT_TRUE(png_size(slurp((out / "b.png").string()), &w, &h));
  EXPECT_EQ(w, 300u);
}

TEST(PlotCommand, LinesCiStylesAndAnEmptyTitleDrawDifferentCharts) {
  const fs::path out = plot_scratch("lines_ci");
  const std::string base = "plot lines --runs " + tiny_sweep().string() + " --obstacles 3 ";
  std::map<std::string, std::string> pngs;
  for (const char* opts : {"--ci bands", "--ci bars", "--ci none", "--ci auto",
                           "--ci bars --title ''", "--ci bars --title X"}) {
    const std::string name = "c" + std::to_string(pngs.size()) + ".png";
    const auto r = run_loopscope(base + opts + " -o " + (out / name).string());
    ASSERT_EQ(r.exit_code, 0) << opts << ": " << r.err;
    pngs[opts] = slurp((out / name).string());
  }
  EXPECT_NE(pngs["--ci bands"], pngs["--ci bars"]);
  EXPECT_NE(pngs["--ci bands"], pngs["--ci none"]);
  EXPECT_NE(pngs["--ci bars"], pngs["--ci none"]);
  EXPECT_NE(pngs["--ci bars --title ''"], pngs["--ci bars --title X"]);
  EXPECT_NE(pngs["--ci bars --title ''"], pngs["--ci bars"]);
  const auto r = run_loopscope(base + "--ci dots -o " + (out / "x.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--ci"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "x.png"));
}

TEST(PlotCommand, VectorOutputsAreTheSameFromRunToRun) {
  const fs::path out = plot_scratch("vector_same");
  for (const char* ext : {"svg", "pdf"}) {
    for (const char* name : {"a", "b"}) {
      const auto r =
          run_loopscope("plot lines --runs " + tiny_sweep().string() + " --obstacles 3 -o " +
                        (out / (std::string(name) + "." + ext)).string());
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    EXPECT_EQ(slurp((out / (std::string("a.") + ext)).string()),
              slurp((out / (std::string("b.") + ext)).string()))
        << ext;
  }
}

TEST(PlotCommand, EmptySelectionIsARuntimeErrorThatSaysWhatThereIs) {
  const fs::path out = plot_scratch("empty");
  const auto r = run_loopscope("plot boxplot --runs " + tiny_sweep().string() +
                               " --vehicles 55 --obstacles 20 -o " + (out / "x.png").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no vehicles for 55 vehicles, 20 obstacles, left-right"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("vehicles 4, 7"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "x.png"));
}

TEST(PlotCommand, MissingOrForeignFilesAreNamed) {
  const fs::path out = plot_scratch("foreign");
  auto r = run_loopscope("plot lines --runs " + out.string() + " --obstacles 3 -o " +
                         (out / "x.png").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find((out / "runs.csv").string()), std::string::npos) << r.err;

  std::ofstream(out / "vehicles.csv") << "id,speed\n1,2\n";
  r = run_loopscope("plot boxplot --runs " + out.string() + " -o " + (out / "x.png").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not a sweep's vehicles.csv"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "x.png"));
}

TEST(PlotCommand, UsageErrorsExitTwo) {
  const std::string runs = " --runs " + tiny_sweep().string() + " --obstacles 3 --vehicles 4";
  auto r = run_loopscope("plot boxplot" + runs + " -o fig.jpg");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(".png, .svg or .pdf"), std::string::npos) << r.err;
  r = run_loopscope("plot boxplot" + runs + " --metric speed -o fig.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("travel, wait"), std::string::npos) << r.err;
  r = run_loopscope("plot boxplot" + runs + " --configs 2,9 -o fig.png");
  EXPECT_EQ(r.exit_code, 2);
  r = run_loopscope("plot boxplot" + runs);  // no -o
  EXPECT_EQ(r.exit_code, 2);
  r = run_loopscope("plot");
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace loopscope

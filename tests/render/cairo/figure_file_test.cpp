#include "render/cairo/figure_file.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <pugixml.hpp>

#include "render/png/png_io.h"
#include "tests/render/chart_test_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::scratch_dir;
using testing::test_fonts;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Nothing but the final file: no temporary left behind.
void expect_only(const fs::path& dir, const std::string& name) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename().string(), name);
  }
}

TEST(FigureFormat, ByExtension) {
  FigureFormat f;
  ASSERT_TRUE(figure_format_for_path("out/fig5.PNG", &f).ok());
  EXPECT_EQ(f, FigureFormat::kPng);
  ASSERT_TRUE(figure_format_for_path("fig.svg", &f).ok());
  EXPECT_EQ(f, FigureFormat::kSvg);
  ASSERT_TRUE(figure_format_for_path("a.b/fig.pdf", &f).ok());
  EXPECT_EQ(f, FigureFormat::kPdf);
  const Status s = figure_format_for_path("a.png/figure", &f);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("a.png/figure"), std::string::npos);
  EXPECT_NE(s.message().find(".png, .svg or .pdf"), std::string::npos);
}

TEST(FigureFile, PngAtDpiOrWidthAndByteIdentical) {
  const fs::path dir = scratch_dir("figure_png");
  const DrawList list = build_boxplot(testing::synthetic_boxplot(), test_fonts());
  CairoCanvas canvas(test_fonts());
  FigureFileOptions options;
  options.dpi = 150;
  ASSERT_TRUE(write_figure_file(canvas, list, (dir / "a.png").string(), options).ok());
  RgbaImage image;
  ASSERT_TRUE(read_png((dir / "a.png").string(), &image).ok());
  EXPECT_EQ(image.width, 1200);  // 8 in x 150 dpi
  EXPECT_EQ(image.height, 750);

  CairoCanvas other(test_fonts());
  ASSERT_TRUE(write_figure_file(other, list, (dir / "b.png").string(), options).ok());
  EXPECT_EQ(slurp(dir / "a.png"), slurp(dir / "b.png"));  // determinism, to the byte

  options.width_px = 640;
  ASSERT_TRUE(write_figure_file(canvas, list, (dir / "c.png").string(), options).ok());
  ASSERT_TRUE(read_png((dir / "c.png").string(), &image).ok());
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 400);
}

TEST(FigureFile, SvgIsXmlOfThePageSize) {
  const fs::path dir = scratch_dir("figure_svg");
  CairoCanvas canvas(test_fonts());
  const DrawList list = build_line_chart(testing::synthetic_line_chart(), test_fonts());
  const fs::path path = dir / "lines.svg";
  ASSERT_TRUE(write_figure_file(canvas, list, path.string()).ok());
  expect_only(dir, "lines.svg");
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_file(path.c_str());
  ASSERT_TRUE(parsed) << parsed.description();
  const pugi::xml_node svg = doc.child("svg");
  ASSERT_TRUE(svg);
  EXPECT_STREQ(svg.attribute("width").value(), "576pt");
  EXPECT_STREQ(svg.attribute("height").value(), "360pt");
  // Text is drawn as glyph outlines from the bundled font: there are glyph symbols.
  EXPECT_NE(slurp(path).find("glyph"), std::string::npos);
}

TEST(FigureFile, PdfOpensInARealReader) {
  const fs::path dir = scratch_dir("figure_pdf");
  CairoCanvas canvas(test_fonts());
  const DrawList list = build_boxplot(testing::synthetic_boxplot(), test_fonts());
  const fs::path path = dir / "box.pdf";
  ASSERT_TRUE(write_figure_file(canvas, list, path.string()).ok());
  EXPECT_EQ(slurp(path).substr(0, 5), "%PDF-");
  // poppler's pdftoppm renders the page at 18 dpi: 8 x 5 in gives 144 x 90 pixels.
  const std::string cmd = "pdftoppm -r 18 -png -singlefile '" + path.string() + "' '" +
                          (dir / "page").string() + "' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  RgbaImage page;
  ASSERT_TRUE(read_png((dir / "page.png").string(), &page).ok());
  EXPECT_EQ(page.width, 144);
  EXPECT_EQ(page.height, 90);
  // Not a blank page: the boxes and text leave dark and coloured pixels.
  int inked = 0;
  for (size_t i = 0; i < page.pixels.size(); i += 4) inked += page.pixels[i] < 200;
  EXPECT_GT(inked, 100);
}

TEST(FigureFile, PdfIsByteIdenticalWithoutATimestamp) {
  const fs::path dir = scratch_dir("figure_pdf_same");
  const DrawList list = build_line_chart(testing::synthetic_line_chart(), test_fonts());
  CairoCanvas a(test_fonts()), b(test_fonts());
  ASSERT_TRUE(write_figure_file(a, list, (dir / "a.pdf").string()).ok());
  ASSERT_TRUE(write_figure_file(b, list, (dir / "b.pdf").string()).ok());
  const std::string bytes = slurp(dir / "a.pdf");
  EXPECT_EQ(bytes, slurp(dir / "b.pdf"));
  EXPECT_EQ(bytes.find("/CreationDate"), std::string::npos);
}

TEST(FigureFile, UnwritablePathFailsCleanly) {
  CairoCanvas canvas(test_fonts());
  const DrawList list = build_boxplot(testing::synthetic_boxplot(), test_fonts());
  for (const char* name :
       {"/nonexistent/dir/fig.png", "/nonexistent/dir/fig.svg", "/nonexistent/dir/fig.pdf"}) {
    const Status s = write_figure_file(canvas, list, name);
    ASSERT_FALSE(s.ok()) << name;
    EXPECT_NE(s.message().find(name), std::string::npos) << s.message();
  }
  const Status s = write_figure_file(canvas, list, "fig.jpg");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("jpg"), std::string::npos);
}

TEST(FigureFile, FailedWriteKeepsTheEarlierFile) {
  const fs::path dir = scratch_dir("figure_keep");
  const fs::path path = dir / "fig.png";
  { std::ofstream(path) << "earlier"; }
  CairoCanvas canvas(test_fonts());
  FigureFileOptions options;
  options.dpi = 1e6;  // absurd: refused before anything is written
  EXPECT_FALSE(write_figure_file(canvas, DrawList(), path.string(), options).ok());
  EXPECT_EQ(slurp(path), "earlier");
  expect_only(dir, "fig.png");
}

}  // namespace
}  // namespace loopscope

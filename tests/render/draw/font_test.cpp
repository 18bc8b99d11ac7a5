#include "render/draw/font.h"

#include <gtest/gtest.h>

#include "tests/render/chart_test_support.h"

namespace loopscope {
namespace {

using testing::test_fonts;

TEST(Font, LoadsTheBundledFonts) {
  const FontSet& fonts = test_fonts();
  ASSERT_TRUE(fonts.regular && fonts.bold);
  EXPECT_GT(fonts.regular->cap_height(10.0), 6.0);  // DejaVu Sans: 0.73 em
  EXPECT_LT(fonts.regular->cap_height(10.0), 8.0);
  EXPECT_GT(fonts.regular->ascent(10.0), fonts.regular->cap_height(10.0));
  EXPECT_LT(fonts.regular->descent(10.0), 0.0);
}

TEST(Font, MissingFileNamesIt) {
  std::shared_ptr<const Font> font;
  const Status s = Font::load("/nonexistent/NoSuch.ttf", &font);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/nonexistent/NoSuch.ttf"), std::string::npos) << s.message();
}

TEST(Font, NotAFontIsRefused) {
  const auto dir = testing::scratch_dir("font_not_a_font");
  const std::string path = (dir / "fake.ttf").string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  std::fputs("this is not a font", f);
  std::fclose(f);
  std::shared_ptr<const Font> font;
  const Status s = Font::load(path, &font);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
}

TEST(Font, WidthScalesLinearlyWithSize) {
  const Font& font = *test_fonts().regular;
  const double w10 = font.text_width("Travel time (s)", 10.0);
  EXPECT_GT(w10, 50.0);
  EXPECT_NEAR(font.text_width("Travel time (s)", 20.0), 2.0 * w10, 1e-9);
}

TEST(Font, LayoutPlacesGlyphsLeftToRight) {
  const GlyphRun run = test_fonts().regular->layout("n = 165", 9.0);
  ASSERT_EQ(run.glyphs.size(), 7u);
  for (size_t i = 1; i < run.x.size(); ++i) EXPECT_GT(run.x[i], run.x[i - 1]);
  EXPECT_GT(run.width, run.x.back());
  for (uint32_t g : run.glyphs) EXPECT_NE(g, 0u);  // every character is in the font
}

TEST(Font, BoldIsWider) {
  EXPECT_GT(test_fonts().bold->text_width("Configuration", 10.0),
            test_fonts().regular->text_width("Configuration", 10.0));
}

TEST(Font, Utf8AndMalformedBytes) {
  const Font& font = *test_fonts().regular;
  EXPECT_EQ(font.layout("\xC2\xB1", 10.0).glyphs.size(), 1u);  // U+00B1 in two bytes
  EXPECT_EQ(font.layout("a\xFF"
                        "b",
                        10.0)
                .glyphs.size(),
            3u);  // the bad byte is one U+FFFD
}

TEST(MeasureText, AnchorsMoveTheBox) {
  TextShape t;
  t.text = "Config";
  t.size = 10.0;
  t.halign = HAlign::kLeft;
  t.valign = VAlign::kBaseline;
  const TextExtent left = measure_text(test_fonts(), t);
  EXPECT_DOUBLE_EQ(left.left, 0.0);
  EXPECT_LT(left.top, 0.0);
  EXPECT_GT(left.bottom, 0.0);
  t.halign = HAlign::kRight;
  const TextExtent right = measure_text(test_fonts(), t);
  EXPECT_DOUBLE_EQ(right.right, 0.0);
  EXPECT_NEAR(right.width(), left.width(), 1e-12);
  t.halign = HAlign::kCenter;
  t.valign = VAlign::kTop;
  const TextExtent centre = measure_text(test_fonts(), t);
  EXPECT_NEAR(centre.left, -0.5 * left.width(), 1e-12);
  // Anchored at the capitals' top: the ascent pokes above by (ascent - cap height) only.
  const Font& f = *test_fonts().regular;
  EXPECT_NEAR(centre.top, f.cap_height(10.0) - f.ascent(10.0), 1e-12);
}

}  // namespace
}  // namespace loopscope

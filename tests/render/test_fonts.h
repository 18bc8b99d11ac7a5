#pragma once
// The bundled fonts (assets/fonts), loaded once for a test binary.

#include <gtest/gtest.h>

#include <string>

#include "render/draw/font.h"

namespace loopscope::testing {

inline const FontSet& test_fonts() {
  static const FontSet fonts = [] {
    FontSet f;
    const Status s = load_font_set(std::string(LOOPSCOPE_ASSET_DIR) + "/fonts", &f);
    EXPECT_TRUE(s.ok()) << s.message();
    return f;
  }();
  return fonts;
}

}  // namespace loopscope::testing

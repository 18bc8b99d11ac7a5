#include "tests/render/golden_image.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "render/png/png_io.h"

namespace loopscope::testing {

namespace fs = std::filesystem;

ImageDifference compare_images(const RgbaImage& actual, const RgbaImage& expected,
                               int bad_pixel_threshold) {
  ImageDifference d;
  d.same_size = actual.width == expected.width && actual.height == expected.height;
  if (!d.same_size) return d;
  double sum[4] = {0, 0, 0, 0};
  const size_t pixels = static_cast<size_t>(actual.width) * actual.height;
  for (size_t i = 0; i < pixels; ++i) {
    bool bad = false;
    for (int c = 0; c < 4; ++c) {
      const int diff = std::abs(actual.pixels[4 * i + c] - expected.pixels[4 * i + c]);
      sum[c] += static_cast<double>(diff) * diff;
      bad = bad || diff > bad_pixel_threshold;
    }
    d.bad_pixels += bad ? 1 : 0;
  }
  for (int c = 0; c < 4; ++c) {
    d.channel_rms[c] = pixels ? std::sqrt(sum[c] / static_cast<double>(pixels)) : 0.0;
    d.max_channel_rms = std::max(d.max_channel_rms, d.channel_rms[c]);
  }
  d.bad_fraction = pixels ? static_cast<double>(d.bad_pixels) / static_cast<double>(pixels) : 0.0;
  return d;
}

bool within(const ImageDifference& d, const GoldenTolerance& t) {
  return d.same_size && d.max_channel_rms <= t.max_channel_rms &&
         d.bad_fraction <= t.max_bad_fraction;
}

std::string golden_path(const std::string& name) {
  return (fs::path(LOOPSCOPE_TEST_DATA).parent_path() / "golden" / (name + ".png")).string();
}

namespace {

RgbaImage diff_image(const RgbaImage& actual, const RgbaImage& expected, int threshold) {
  RgbaImage out(expected.width, expected.height);
  for (int y = 0; y < expected.height; ++y) {
    for (int x = 0; x < expected.width; ++x) {
      const uint8_t* a = actual.at(x, y);
      const uint8_t* e = expected.at(x, y);
      int worst = 0;
      for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(a[c] - e[c]));
      uint8_t* o = out.at(x, y);
      const auto grey = static_cast<uint8_t>(192 + (e[0] + e[1] + e[2]) / 12);  // faded
      if (worst > threshold) {
        o[0] = 255, o[1] = 0, o[2] = 255;
      } else if (worst > 0) {
        o[0] = 255, o[1] = o[2] = static_cast<uint8_t>(std::max(0, 200 - 3 * worst));
      } else {
        o[0] = o[1] = o[2] = grey;
      }
      o[3] = 255;
    }
  }
  return out;
}

std::string failure_path(const std::string& name, const char* kind) {
  const fs::path p =
      fs::path(LOOPSCOPE_TEST_BUILD_DIR) / "golden-failures" / (name + "." + kind + ".png");
  fs::create_directories(p.parent_path());
  return p.string();
}

}  // namespace

::testing::AssertionResult matches_golden(const RgbaImage& actual, const std::string& name,
                                          const GoldenTolerance& tolerance) {
  const std::string golden = golden_path(name);
  const char* update = std::getenv("UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    fs::create_directories(fs::path(golden).parent_path());
    if (Status s = write_png(actual, golden); !s.ok()) {
      return ::testing::AssertionFailure() << "UPDATE_GOLDEN=1: " << s.message();
    }
    std::cerr << "UPDATE_GOLDEN=1: rewrote " << golden << "\n";
    return ::testing::AssertionSuccess();
  }

  if (!fs::exists(golden)) {
    const std::string actual_path = failure_path(name, "actual");
    (void)write_png(actual, actual_path);
    return ::testing::AssertionFailure()
           << "no golden image " << golden << "; the rendered image is " << actual_path
           << ". If it is right, create the golden file on purpose: rerun the test with "
              "UPDATE_GOLDEN=1 and commit "
           << golden;
  }
  RgbaImage expected;
  if (Status s = read_png(golden, &expected); !s.ok()) {
    return ::testing::AssertionFailure() << s.message();
  }
  const ImageDifference d = compare_images(actual, expected, tolerance.bad_pixel_threshold);
  if (within(d, tolerance)) return ::testing::AssertionSuccess();

  const std::string actual_path = failure_path(name, "actual");
  const std::string expected_path = failure_path(name, "expected");
  (void)write_png(actual, actual_path);
  (void)write_png(expected, expected_path);
  std::ostringstream why;
  if (!d.same_size) {
    why << "size " << actual.width << "x" << actual.height << ", golden " << expected.width << "x"
        << expected.height;
  } else {
    const std::string diff_path = failure_path(name, "diff");
    (void)write_png(diff_image(actual, expected, tolerance.bad_pixel_threshold), diff_path);
    why << "channel RMS R " << d.channel_rms[0] << " G " << d.channel_rms[1] << " B "
        << d.channel_rms[2] << " A " << d.channel_rms[3] << " (limit " << tolerance.max_channel_rms
        << "), " << d.bad_pixels << " pixels (" << 100.0 * d.bad_fraction << "%, limit "
        << 100.0 * tolerance.max_bad_fraction << "%) differ by more than "
        << tolerance.bad_pixel_threshold << "; diff: " << diff_path;
  }
  return ::testing::AssertionFailure()
         << name << " differs from " << golden << ": " << why.str() << "; actual: " << actual_path
         << ", expected: " << expected_path
         << " (if the change is intended, rerun with UPDATE_GOLDEN=1)";
}

}  // namespace loopscope::testing

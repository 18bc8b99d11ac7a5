#pragma once
// A plain 8-bit RGBA image (straight alpha, rows top to bottom, no padding): what
// rasterizers hand out and what golden-image tests compare.

#include <cstdint>
#include <vector>

namespace loopscope {

struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // width * height * 4 bytes: R, G, B, A

  RgbaImage() = default;
  RgbaImage(int w, int h) : width(w), height(h), pixels(static_cast<size_t>(w) * h * 4, 0) {}

  uint8_t* at(int x, int y) { return pixels.data() + (static_cast<size_t>(y) * width + x) * 4; }
  const uint8_t* at(int x, int y) const {
    return pixels.data() + (static_cast<size_t>(y) * width + x) * 4;
  }
  bool operator==(const RgbaImage&) const = default;
};

}  // namespace loopscope

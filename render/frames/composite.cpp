#include "render/frames/composite.h"

#include <cassert>
#include <cstring>

namespace loopscope {

namespace {

inline uint32_t div255(uint32_t v) { return (v + 127) / 255; }

}  // namespace

void composite_over(const Argb32View& top, RgbaImage* base) {
  assert(top.width == base->width && top.height == base->height &&
         "the text layer and the image it goes over must be the same size");
  for (int y = 0; y < top.height; ++y) {
    const uint8_t* src = top.data + static_cast<ptrdiff_t>(y) * top.stride;
    uint8_t* dst = base->at(0, y);
    for (int x = 0; x < top.width; ++x, src += 4, dst += 4) {
      // A text layer is mostly empty: skip transparent pixels eight at a time.
      while (x + 8 <= top.width) {
        uint64_t w[4];
        std::memcpy(w, src, sizeof w);
        if ((w[0] | w[1] | w[2] | w[3]) != 0) break;
        x += 8, src += 32, dst += 32;
      }
      if (x >= top.width) break;
      uint32_t v;
      std::memcpy(&v, src, 4);  // native-endian ARGB, premultiplied
      if (v == 0) continue;
      const uint32_t sa = v >> 24;
      const uint32_t sr = (v >> 16) & 0xFF, sg = (v >> 8) & 0xFF, sb = v & 0xFF;
      const uint32_t da = dst[3];
      if (da == 255) {  // opaque below (every frame): out = src + dst * (1 - sa)
        const uint32_t keep = 255 - sa;
        dst[0] = static_cast<uint8_t>(sr + div255(dst[0] * keep));
        dst[1] = static_cast<uint8_t>(sg + div255(dst[1] * keep));
        dst[2] = static_cast<uint8_t>(sb + div255(dst[2] * keep));
        continue;
      }
      // General case: premultiply below, compose, and return to straight alpha.
      const uint32_t keep = 255 - sa;
      const uint32_t out_a = sa + div255(da * keep);
      if (out_a == 0) continue;
      const auto channel = [&](uint32_t s, uint8_t d) {
        const uint32_t premul = s + div255(div255(d * da) * keep);
        const uint32_t straight = (premul * 255 + out_a / 2) / out_a;
        return static_cast<uint8_t>(straight > 255 ? 255 : straight);
      };
      dst[0] = channel(sr, dst[0]);
      dst[1] = channel(sg, dst[1]);
      dst[2] = channel(sb, dst[2]);
      dst[3] = static_cast<uint8_t>(out_a);
    }
  }
}

void copy_argb32(const Argb32View& image, RgbaImage* out) {
  if (out->width != image.width || out->height != image.height) {
    *out = RgbaImage(image.width, image.height);
  }
  for (int y = 0; y < image.height; ++y) {
    const uint8_t* src = image.data + static_cast<ptrdiff_t>(y) * image.stride;
    uint8_t* dst = out->at(0, y);
    for (int x = 0; x < image.width; ++x, src += 4, dst += 4) {
      uint32_t v;
      std::memcpy(&v, src, 4);
      const uint32_t a = v >> 24;
      uint32_t r = (v >> 16) & 0xFF, g = (v >> 8) & 0xFF, b = v & 0xFF;
      if (a != 255 && a != 0) {
        r = (r * 255 + a / 2) / a;
        g = (g * 255 + a / 2) / a;
        b = (b * 255 + a / 2) / a;
      }
      dst[0] = static_cast<uint8_t>(r);
      dst[1] = static_cast<uint8_t>(g);
      dst[2] = static_cast<uint8_t>(b);
      dst[3] = static_cast<uint8_t>(a);
    }
  }
}

}  // namespace loopscope

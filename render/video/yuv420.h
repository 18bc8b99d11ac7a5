#pragma once
// Frames as the video encoder takes them: 8-bit planar YUV 4:2:0 (yuv420p) with BT.601
// coefficients in limited range (Y 16..235, Cb/Cr 16..240), what libswscale makes by
// default and what the MP4 is tagged with. We convert ourselves rather than through
// libswscale: integer arithmetic, the same bytes on every machine and thread count, a few
// times faster, and callable on the threads that draw the frames (render/frames/frame_video.h).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "render/draw/image.h"

namespace loopscope {

struct Yuv420Image {
  int width = 0;              // even
  int height = 0;             // even
  std::vector<uint8_t> y;     // width * height, rows top to bottom
  std::vector<uint8_t> u, v;  // (width / 2) * (height / 2): Cb and Cr, one per 2x2 block
};

// *out = `image` in yuv420p, reusing out's buffers. Each chroma sample is the mean of its
// 2x2 block (centred siting); alpha is ignored (frames are opaque). REQUIRES: even size.
void rgba_to_yuv420(const RgbaImage& image, Yuv420Image* out);

// The same for rows [row_begin, row_end) only, both even, into an *out already sized by
// size_yuv420: disjoint bands may be converted on different threads at once.
void size_yuv420(int width, int height, Yuv420Image* out);
void rgba_to_yuv420_rows(const RgbaImage& image, int row_begin, int row_end, Yuv420Image* out);

}  // namespace loopscope

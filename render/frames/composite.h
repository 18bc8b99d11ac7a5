#pragma once
// Cairo's pixels into the frame's RgbaImage: its text layer over the GL image (Porter-Duff
// "over" of premultiplied ARGB32 onto straight-alpha RGBA), or its whole image copied.

#include <cstddef>

#include "render/draw/image.h"
#include "render/png/png_io.h"

namespace loopscope {

// base = top over base. Pixels where `top` is transparent are left as they are (most of a
// text layer), so the cost is mostly the read of `top`. REQUIRES: same size.
void composite_over(const Argb32View& top, RgbaImage* base);

// *out = `image` as straight RGBA, reusing out's buffer (render/png/png_io.h's
// rgba_from_argb32 makes a new one). Opaque pixels, all of a frame's, are a plain swizzle.
void copy_argb32(const Argb32View& image, RgbaImage* out);

}  // namespace loopscope

#pragma once
// PNG files. Written by our own encoder (render/png/png_deflate.h: deflate specialised for
// images whose rows repeat, on up to four threads), unfiltered, 8-bit RGB when opaque:
// a 1600x1000 figure in 2-4 ms, where libpng at zlib level 1 (4x faster than Cairo's own
// writer, docs/charts.md) took 9-14. Same pixels, same bytes, for any thread count. Written
// atomically (sim/base/file_io.h). Reading goes through libpng.

#include <cstdint>
#include <string>

#include "render/draw/image.h"
#include "sim/base/status.h"

namespace loopscope {

// A view of Cairo's image format: 32-bit native-endian ARGB, premultiplied alpha.
struct Argb32View {
  const uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  int stride = 0;  // bytes a row
};

// Opaque images are written as 8-bit RGB, others as 8-bit RGBA (straight alpha).
// `threads`: at most this many encode (0: up to four, as the machine has cores); the file
// is the same for every value.
Status write_png(const RgbaImage& image, const std::string& path, unsigned threads = 0);
Status write_png(const Argb32View& image, const std::string& path, unsigned threads = 0);

// Reads any PNG as 8-bit RGBA: the file (sim/base/file_io.h; larger than 512 MiB is
// refused) decoded by libpng. Errors name the file.
Status read_png(const std::string& path, RgbaImage* out);

// Cairo's premultiplied ARGB32 as straight RGBA.
RgbaImage rgba_from_argb32(const Argb32View& image);

}  // namespace loopscope

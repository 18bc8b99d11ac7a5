#include "render/png/png_io.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <vector>

#include <png.h>
#include <zlib.h>

#include "render/png/png_deflate.h"
#include "sim/base/file_io.h"
#include "sim/base/thread_count.h"

namespace loopscope {

namespace {

// Produces row `y` of the image into `out` (width * 3 or width * 4 bytes), and says whether
// row y equals row y - 1.
struct RowSource {
  std::function<void(int y, uint8_t* out)> fill;
  std::function<bool(int y)> same_as_previous;
};

void put32(std::string* out, uint32_t v) {
  const char bytes[4] = {static_cast<char>(v >> 24), static_cast<char>(v >> 16),
                         static_cast<char>(v >> 8), static_cast<char>(v)};
  out->append(bytes, 4);
}

void put_chunk(std::string* out, const char type[4], const uint8_t* data, size_t size) {
  put32(out, static_cast<uint32_t>(size));
  const size_t start = out->size();
  out->append(type, 4);
  if (size) out->append(reinterpret_cast<const char*>(data), size);
  const auto* typed = reinterpret_cast<const Bytef*>(out->data() + start);
  put32(out, static_cast<uint32_t>(crc32(0L, typed, static_cast<uInt>(size + 4))));
}

constexpr unsigned kMaxThreads = 4;
// read_png refuses larger files before reading them: a frame of the largest size
// (render/frames/frame_limits.h, 67 million RGBA pixels) is at most 256 MiB unpacked.
constexpr int64_t kMaxPngFileBytes = int64_t{512} << 20;

// The whole PNG file in memory: signature, IHDR, the zlib stream in one IDAT chunk a band,
// IEND.
void encode_png(int width, int height, bool alpha, const RowSource& rows, unsigned threads,
                std::string* out) {
  const size_t pixel_bytes = alpha ? 4 : 3;
  const size_t stride = static_cast<size_t>(width) * pixel_bytes + 1;
  if (threads == 0) threads = std::min(kMaxThreads, static_cast<unsigned>(core_count()));
  FilteredRows filtered;
  filtered.fill = [&](int y, uint8_t* line) {
    line[0] = 0;  // filter type 0: none
    rows.fill(y, line + 1);
  };
  filtered.same_as_previous = rows.same_as_previous;
  const DeflatedRows deflated = deflate_rows(height, stride, pixel_bytes, filtered, threads);

  size_t total = 64;
  for (const auto& band : deflated.bands) total += band.size() + 12;
  out->clear();
  out->reserve(total);
  out->append("\x89PNG\r\n\x1a\n", 8);
  uint8_t ihdr[13];
  for (int k = 0; k < 4; ++k) {
    ihdr[k] = static_cast<uint8_t>(static_cast<uint32_t>(width) >> (24 - 8 * k));
    ihdr[4 + k] = static_cast<uint8_t>(static_cast<uint32_t>(height) >> (24 - 8 * k));
  }
  ihdr[8] = 8;                         // bits a channel
  ihdr[9] = alpha ? 6 : 2;             // RGBA or RGB
  ihdr[10] = ihdr[11] = ihdr[12] = 0;  // deflate, the standard filter set, no interlace
  put_chunk(out, "IHDR", ihdr, sizeof ihdr);
  // zlib's header: deflate with a 32 KiB window, "fastest" (0x78 0x01 is a multiple of 31).
  const uint8_t zlib_header[2] = {0x78, 0x01};
  put_chunk(out, "IDAT", zlib_header, 2);
  for (const auto& band : deflated.bands) put_chunk(out, "IDAT", band.data(), band.size());
  const uint32_t a = deflated.adler;
  const uint8_t trailer[4] = {static_cast<uint8_t>(a >> 24), static_cast<uint8_t>(a >> 16),
                              static_cast<uint8_t>(a >> 8), static_cast<uint8_t>(a)};
  put_chunk(out, "IDAT", trailer, 4);
  put_chunk(out, "IEND", nullptr, 0);
}

Status write_rows(const std::string& path, int width, int height, bool alpha, unsigned threads,
                  const RowSource& rows) {
  if (width <= 0 || height <= 0)
    return Status::InvalidArgument(path + ": cannot write an empty image");
  std::string bytes;
  encode_png(width, height, alpha, rows, threads, &bytes);
  return write_file(path, bytes);
}

inline uint32_t load_pixel(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);  // native-endian, as Cairo stores it
  return v;
}

inline uint8_t unpremultiply(uint32_t c, uint32_t a) {
  return static_cast<uint8_t>((c * 255 + a / 2) / a);
}

bool argb32_opaque(const Argb32View& image) {
  for (int y = 0; y < image.height; ++y) {
    const uint8_t* src = image.data + static_cast<ptrdiff_t>(y) * image.stride;
    uint32_t all = 0xFFFFFFFFu;  // AND of the row's pixels: branch-free, so it vectorizes
    for (int x = 0; x < image.width; ++x) all &= load_pixel(src + 4 * x);
    if ((all >> 24) != 255) return false;
  }
  return true;
}

}  // namespace

Status write_png(const RgbaImage& image, const std::string& path, unsigned threads) {
  uint8_t alpha = 255;
  for (size_t i = 3; i < image.pixels.size(); i += 4) alpha &= image.pixels[i];
  const bool opaque = alpha == 255;
  const size_t row_bytes = static_cast<size_t>(image.width) * 4;
  const auto row = [&](int y) { return image.pixels.data() + static_cast<size_t>(y) * row_bytes; };
  RowSource source;
  source.same_as_previous = [&](int y) { return std::memcmp(row(y), row(y - 1), row_bytes) == 0; };
  source.fill = [&](int y, uint8_t* out) {
    const uint8_t* src = row(y);
    if (!opaque) {
      std::memcpy(out, src, row_bytes);
      return;
    }
    for (int x = 0; x < image.width; ++x, src += 4, out += 3) {
      out[0] = src[0];
      out[1] = src[1];
      out[2] = src[2];
    }
  };
  return write_rows(path, image.width, image.height, !opaque, threads, source);
}

Status write_png(const Argb32View& image, const std::string& path, unsigned threads) {
  const bool opaque = argb32_opaque(image);
  const auto row = [&](int y) { return image.data + static_cast<ptrdiff_t>(y) * image.stride; };
  const size_t row_bytes = static_cast<size_t>(image.width) * 4;
  RowSource source;
  source.same_as_previous = [&](int y) { return std::memcmp(row(y), row(y - 1), row_bytes) == 0; };
  source.fill = [&](int y, uint8_t* out) {
    const uint8_t* src = row(y);
    for (int x = 0; x < image.width; ++x) {
      const uint32_t v = load_pixel(src + 4 * x);
      const uint32_t a = v >> 24;
      uint8_t r = static_cast<uint8_t>(v >> 16), g = static_cast<uint8_t>(v >> 8),
              b = static_cast<uint8_t>(v);
      if (opaque) {
        *out++ = r;
        *out++ = g;
        *out++ = b;
        continue;
      }
      if (a != 0 && a != 255) {
        r = unpremultiply(r, a);
        g = unpremultiply(g, a);
        b = unpremultiply(b, a);
      }
      *out++ = r;
      *out++ = g;
      *out++ = b;
      *out++ = static_cast<uint8_t>(a);
    }
  };
  return write_rows(path, image.width, image.height, !opaque, threads, source);
}

RgbaImage rgba_from_argb32(const Argb32View& image) {
  RgbaImage out(image.width, image.height);
  for (int y = 0; y < image.height; ++y) {
    const uint8_t* src = image.data + static_cast<ptrdiff_t>(y) * image.stride;
    for (int x = 0; x < image.width; ++x) {
      const uint32_t v = load_pixel(src + 4 * x);
      const uint32_t a = v >> 24;
      uint8_t* px = out.at(x, y);
      px[0] = static_cast<uint8_t>(v >> 16);
      px[1] = static_cast<uint8_t>(v >> 8);
      px[2] = static_cast<uint8_t>(v);
      px[3] = static_cast<uint8_t>(a);
      if (a != 0 && a != 255) {
        for (int c = 0; c < 3; ++c) px[c] = unpremultiply(px[c], a);
      }
    }
  }
  return out;
}

Status read_png(const std::string& path, RgbaImage* out) {
  std::string bytes;
  if (Status s = read_file(path, kMaxPngFileBytes, "the PNG file", &bytes); !s.ok()) return s;
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) {
    return Status::Corrupt(path + ": cannot read as PNG: " + image.message);
  }
  image.format = PNG_FORMAT_RGBA;
  RgbaImage result(static_cast<int>(image.width), static_cast<int>(image.height));
  if (!png_image_finish_read(&image, nullptr, result.pixels.data(), 0, nullptr)) {
    const std::string why = image.message;
    png_image_free(&image);
    return Status::Corrupt(path + ": cannot decode the PNG: " + why);
  }
  *out = std::move(result);
  return Status::Ok();
}

}  // namespace loopscope

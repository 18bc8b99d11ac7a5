#include "render/png/png_deflate.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include <zlib.h>

namespace loopscope {
namespace {

// Rows of `stride` bytes, each starting with filter byte 0.
struct Rows {
  size_t stride = 0;
  int height = 0;
  std::vector<uint8_t> data;
  uint8_t* row(int y) { return data.data() + static_cast<size_t>(y) * stride; }
};

Rows make_rows(int width, int height, size_t pixel_bytes) {
  Rows r;
  r.stride = static_cast<size_t>(width) * pixel_bytes + 1;
  r.height = height;
  r.data.assign(r.stride * static_cast<size_t>(height), 0);
  return r;
}

FilteredRows source_of(Rows& rows) {
  FilteredRows s;
  s.fill = [&rows](int y, uint8_t* out) { std::memcpy(out, rows.row(y), rows.stride); };
  s.same_as_previous = [&rows](int y) {
    return std::memcmp(rows.row(y), rows.row(y - 1), rows.stride) == 0;
  };
  return s;
}

// The encoder's output wrapped as zlib would (header, bands, Adler-32), inflated by zlib.
std::vector<uint8_t> inflate_back(const DeflatedRows& d, size_t expected_size) {
  std::vector<uint8_t> stream{0x78, 0x01};
  for (const auto& band : d.bands) stream.insert(stream.end(), band.begin(), band.end());
  for (int shift : {24, 16, 8, 0}) stream.push_back(static_cast<uint8_t>(d.adler >> shift));
  std::vector<uint8_t> out(expected_size + 16);
  uLongf size = static_cast<uLongf>(out.size());
  const int rc = uncompress(out.data(), &size, stream.data(), static_cast<uLong>(stream.size()));
  EXPECT_EQ(rc, Z_OK) << "zlib refused the stream (bad deflate data or Adler-32)";
  out.resize(rc == Z_OK ? size : 0);
  return out;
}

void expect_round_trip(Rows& rows, size_t pixel_bytes, unsigned threads = 1) {
  const DeflatedRows d =
      deflate_rows(rows.height, rows.stride, pixel_bytes, source_of(rows), threads);
  EXPECT_EQ(inflate_back(d, rows.data.size()), rows.data);
}

// A xorshift stream: noise that no match can shorten.
uint8_t noise(uint32_t* state) {
  *state ^= *state << 13;
  *state ^= *state >> 17;
  *state ^= *state << 5;
  return static_cast<uint8_t>(*state);
}

TEST(PngDeflate, NoiseIsAllLiterals) {
  for (size_t bpp : {3, 4}) {
    Rows rows = make_rows(97, 31, bpp);
    uint32_t state = 12345;
    for (int y = 0; y < rows.height; ++y) {
      for (size_t i = 1; i < rows.stride; ++i) rows.row(y)[i] = noise(&state);
    }
    expect_round_trip(rows, bpp);
  }
}

TEST(PngDeflate, RepeatedRowsRunsAndShortTails) {
  // A chart-like picture: white, a box with an edge, a vertical line, some noise pixels.
  Rows rows = make_rows(301, 120, 3);
  uint32_t state = 7;
  for (int y = 0; y < rows.height; ++y) {
    uint8_t* r = rows.row(y);
    std::memset(r + 1, 255, rows.stride - 1);
    for (int x = 50; x < 52; ++x) r[1 + 3 * x] = 0;  // vertical line
    if (y >= 30 && y < 90) {
      for (int x = 100; x < 200; ++x) r[1 + 3 * x + 1] = 0x9E;  // a filled box
    }
    if (y % 17 == 0) {
      for (int x = 0; x < 40; ++x) r[1 + 3 * x + 2] = noise(&state);  // text-like rows
    }
  }
  expect_round_trip(rows, 3);
}

TEST(PngDeflate, TinyImages) {
  for (int w : {1, 2, 3}) {
    for (int h : {1, 2, 5}) {
      Rows rows = make_rows(w, h, 4);
      for (size_t i = 0; i < rows.data.size(); ++i) {
        if (i % rows.stride) rows.data[i] = static_cast<uint8_t>(i * 31);
      }
      SCOPED_TRACE(::testing::Message() << w << "x" << h);
      expect_round_trip(rows, 4);
    }
  }
}

TEST(PngDeflate, RowsWiderThanTheWindowUseRunsOnly) {
  Rows rows = make_rows(11000, 3, 3);  // stride 33001 > 32768: the row above is out of reach
  for (int y = 0; y < rows.height; ++y) {
    for (size_t i = 1; i < rows.stride; ++i) rows.row(y)[i] = static_cast<uint8_t>((i / 700) * 40);
  }
  expect_round_trip(rows, 3);
}

TEST(PngDeflate, ManyBandsSameBytesForAnyThreadCount) {
  Rows rows = make_rows(400, 900, 3);  // 1201-byte rows: several bands of ~256 KiB
  uint32_t state = 99;
  for (int y = 0; y < rows.height; ++y) {
    uint8_t* r = rows.row(y);
    std::memset(r + 1, 255, rows.stride - 1);
    if (y % 7 == 0) {
      for (int k = 0; k < 30; ++k) r[1 + (noise(&state) % (rows.stride - 1))] = noise(&state);
    }
  }
  const DeflatedRows one = deflate_rows(rows.height, rows.stride, 3, source_of(rows), 1);
  ASSERT_GT(one.bands.size(), 2u);
  for (unsigned threads : {2u, 3u, 8u}) {
    const DeflatedRows many = deflate_rows(rows.height, rows.stride, 3, source_of(rows), threads);
    EXPECT_EQ(many.bands, one.bands) << threads;
    EXPECT_EQ(many.adler, one.adler);
  }
  EXPECT_EQ(inflate_back(one, rows.data.size()), rows.data);
  // Repeated rows cost a few bytes: far below the raw size.
  size_t compressed = 0;
  for (const auto& b : one.bands) compressed += b.size();
  EXPECT_LT(compressed, rows.data.size() / 20);
}

}  // namespace
}  // namespace loopscope

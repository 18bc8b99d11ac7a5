#include "render/video/yuv420.h"

#include <cassert>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace loopscope {

namespace {

// BT.601 limited range in fixed point: Y = 16 + (219/255)(Kr R + Kg G + Kb B), and
// Cb, Cr = 128 + (224/255)(B - Y', R - Y') / (2 (1 - Kb or Kr)). Luma weights have 15
// fractional bits (so they fit the signed 16-bit multiplies of SSE2), chroma weights 16,
// applied to the sum of a 2x2 block (so 18 bits in all). Cb's green weight is rounded so
// that each chroma row sums to zero: grey stays exactly 128.
constexpr int kYr = 8414, kYg = 16519, kYb = 3208;
constexpr int kYOffset = (16 << 15) + (1 << 14);  // 16, and rounding
constexpr int kUr = -9714, kUg = -19070, kUb = 28784;
constexpr int kVr = 28784, kVg = -24103, kVb = -4681;
constexpr int kCOffset = (128 << 18) + (1 << 17);  // 128, and rounding
static_assert(kUr + kUg + kUb == 0 && kVr + kVg + kVb == 0, "grey must have no chroma");

inline uint8_t luma(const uint8_t* p) {
  return static_cast<uint8_t>((kYr * p[0] + kYg * p[1] + kYb * p[2] + kYOffset) >> 15);
}

// From the sums of a 2x2 block's channels (0..1020).
inline uint8_t chroma(int cr, int cg, int cb, int r, int g, int b) {
  return static_cast<uint8_t>((cr * r + cg * g + cb * b + kCOffset) >> 18);
}

// Blocks [x_begin, half) of one row pair, one at a time: what SIMD leaves over (or all).
void convert_scalar(const uint8_t* top, const uint8_t* bottom, int x_begin, int half, uint8_t* y0,
                    uint8_t* y1, uint8_t* u, uint8_t* v) {
  for (int x = x_begin; x < half; ++x) {
    const uint8_t* a = top + 8 * x;
    const uint8_t* b = bottom + 8 * x;
    y0[2 * x] = luma(a);
    y0[2 * x + 1] = luma(a + 4);
    y1[2 * x] = luma(b);
    y1[2 * x + 1] = luma(b + 4);
    const int r = a[0] + a[4] + b[0] + b[4];
    const int g = a[1] + a[5] + b[1] + b[5];
    const int bl = a[2] + a[6] + b[2] + b[6];
    u[x] = chroma(kUr, kUg, kUb, r, g, bl);
    v[x] = chroma(kVr, kVg, kVb, r, g, bl);
  }
}

#if defined(__SSE2__)
// The same integer arithmetic as convert_scalar, 8 pixels of each row (4 blocks) a step:
// the bytes are identical. pmaddwd multiplies 16-bit channels by 16-bit weights and adds
// neighbouring products; the two halves of a pixel (R w + G w, B w + A 0) are then added.

// (even lanes of a and b) + (odd lanes of a and b): per-pixel sums of pmaddwd's pairs.
inline __m128i add_pairs(__m128i a, __m128i b) {
  const __m128 fa = _mm_castsi128_ps(a), fb = _mm_castsi128_ps(b);
  const __m128i even = _mm_castps_si128(_mm_shuffle_ps(fa, fb, _MM_SHUFFLE(2, 0, 2, 0)));
  const __m128i odd = _mm_castps_si128(_mm_shuffle_ps(fa, fb, _MM_SHUFFLE(3, 1, 3, 1)));
  return _mm_add_epi32(even, odd);
}

// 8 luma values of 8 pixels given as 16-bit channels (two pixels per register).
inline __m128i luma8(__m128i p01, __m128i p23, __m128i p45, __m128i p67) {
  const __m128i w = _mm_setr_epi16(kYr, kYg, kYb, 0, kYr, kYg, kYb, 0);
  const __m128i offset = _mm_set1_epi32(kYOffset);
  const __m128i lo = _mm_srai_epi32(
      _mm_add_epi32(add_pairs(_mm_madd_epi16(p01, w), _mm_madd_epi16(p23, w)), offset), 15);
  const __m128i hi = _mm_srai_epi32(
      _mm_add_epi32(add_pairs(_mm_madd_epi16(p45, w), _mm_madd_epi16(p67, w)), offset), 15);
  return _mm_packs_epi32(lo, hi);  // 8 x 16 bits, 16..235
}

inline __m128i chroma4(__m128i s01, __m128i s23, __m128i w) {
  const __m128i offset = _mm_set1_epi32(kCOffset);
  return _mm_srai_epi32(
      _mm_add_epi32(add_pairs(_mm_madd_epi16(s01, w), _mm_madd_epi16(s23, w)), offset), 18);
}

// Returns the number of blocks done (a multiple of 4).
int convert_sse2(const uint8_t* top, const uint8_t* bottom, int half, uint8_t* y0, uint8_t* y1,
                 uint8_t* u, uint8_t* v) {
  const __m128i zero = _mm_setzero_si128();
  const __m128i wu = _mm_setr_epi16(kUr, kUg, kUb, 0, kUr, kUg, kUb, 0);
  const __m128i wv = _mm_setr_epi16(kVr, kVg, kVb, 0, kVr, kVg, kVb, 0);
  int x = 0;
  for (; x + 4 <= half; x += 4) {
    const __m128i ta = _mm_loadu_si128(reinterpret_cast<const __m128i*>(top + 8 * x));
    const __m128i tb = _mm_loadu_si128(reinterpret_cast<const __m128i*>(top + 8 * x + 16));
    const __m128i ba = _mm_loadu_si128(reinterpret_cast<const __m128i*>(bottom + 8 * x));
    const __m128i bb = _mm_loadu_si128(reinterpret_cast<const __m128i*>(bottom + 8 * x + 16));
    const __m128i t01 = _mm_unpacklo_epi8(ta, zero), t23 = _mm_unpackhi_epi8(ta, zero);
    const __m128i t45 = _mm_unpacklo_epi8(tb, zero), t67 = _mm_unpackhi_epi8(tb, zero);
    const __m128i b01 = _mm_unpacklo_epi8(ba, zero), b23 = _mm_unpackhi_epi8(ba, zero);
    const __m128i b45 = _mm_unpacklo_epi8(bb, zero), b67 = _mm_unpackhi_epi8(bb, zero);
    const __m128i ytop = luma8(t01, t23, t45, t67), ybottom = luma8(b01, b23, b45, b67);
    _mm_storel_epi64(reinterpret_cast<__m128i*>(y0 + 2 * x), _mm_packus_epi16(ytop, ytop));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(y1 + 2 * x), _mm_packus_epi16(ybottom, ybottom));
    // Vertical sums per pixel, then each block's two pixels added: blocks 0,1 and 2,3.
    const __m128i v01 = _mm_add_epi16(t01, b01), v23 = _mm_add_epi16(t23, b23);
    const __m128i v45 = _mm_add_epi16(t45, b45), v67 = _mm_add_epi16(t67, b67);
    const __m128i s01 = _mm_add_epi16(_mm_unpacklo_epi64(v01, v23), _mm_unpackhi_epi64(v01, v23));
    const __m128i s23 = _mm_add_epi16(_mm_unpacklo_epi64(v45, v67), _mm_unpackhi_epi64(v45, v67));
    const __m128i cu = chroma4(s01, s23, wu), cv = chroma4(s01, s23, wv);
    const __m128i packed = _mm_packus_epi16(_mm_packs_epi32(cu, cv), zero);  // 4 U, 4 V
    const int uv_lo = _mm_cvtsi128_si32(packed);
    const int uv_hi = _mm_cvtsi128_si32(_mm_srli_si128(packed, 4));
    for (int k = 0; k < 4; ++k) {
      u[x + k] = static_cast<uint8_t>(uv_lo >> (8 * k));
      v[x + k] = static_cast<uint8_t>(uv_hi >> (8 * k));
    }
  }
  return x;
}
#endif

}  // namespace

void size_yuv420(int width, int height, Yuv420Image* out) {
  assert(width % 2 == 0 && height % 2 == 0);
  out->width = width;
  out->height = height;
  out->y.resize(static_cast<size_t>(width) * height);
  out->u.resize(static_cast<size_t>(width / 2) * (height / 2));
  out->v.resize(out->u.size());
}

void rgba_to_yuv420_rows(const RgbaImage& image, int row_begin, int row_end, Yuv420Image* out) {
  assert(row_begin % 2 == 0 && row_end % 2 == 0 && row_end <= image.height);
  assert(out->width == image.width && out->height == image.height);
  const int w = image.width, half = w / 2;
  for (int row = row_begin; row < row_end; row += 2) {
    const uint8_t* top = image.at(0, row);
    const uint8_t* bottom = image.at(0, row + 1);
    uint8_t* y0 = out->y.data() + static_cast<size_t>(row) * w;
    uint8_t* y1 = y0 + w;
    uint8_t* u = out->u.data() + static_cast<size_t>(row / 2) * half;
    uint8_t* v = out->v.data() + static_cast<size_t>(row / 2) * half;
    int done = 0;
#if defined(__SSE2__)
    done = convert_sse2(top, bottom, half, y0, y1, u, v);
#endif
    convert_scalar(top, bottom, done, half, y0, y1, u, v);
  }
}

void rgba_to_yuv420(const RgbaImage& image, Yuv420Image* out) {
  size_yuv420(image.width, image.height, out);
  rgba_to_yuv420_rows(image, 0, image.height, out);
}

}  // namespace loopscope

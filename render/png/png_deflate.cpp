#include "render/png/png_deflate.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cassert>
#include <cstring>
#include <thread>

#include <zlib.h>

namespace loopscope {

namespace {

constexpr size_t kMaxMatch = 258;
constexpr size_t kMaxDistance = 32768;
// About this much image data a band: enough bands for four threads to share a figure.
constexpr size_t kBandBytes = 256 * 1024;

// Appends bits least significant first, as deflate packs them.
class BitWriter {
 public:
  explicit BitWriter(std::vector<uint8_t>* out) : out_(out) {}
  void put(uint32_t bits, int count) {
    buffer_ |= static_cast<uint64_t>(bits) << filled_;
    filled_ += count;
    while (filled_ >= 8) {
      out_->push_back(static_cast<uint8_t>(buffer_));
      buffer_ >>= 8;
      filled_ -= 8;
    }
  }
  void align() {
    if (filled_ > 0) put(0, 8 - filled_);
  }

 private:
  std::vector<uint8_t>* out_;
  uint64_t buffer_ = 0;
  int filled_ = 0;
};

uint32_t reversed(uint32_t code, int length) {
  uint32_t r = 0;
  for (int i = 0; i < length; ++i) r |= ((code >> i) & 1u) << (length - 1 - i);
  return r;
}

struct Code {
  uint32_t bits = 0;  // ready to put(): already bit-reversed, extra bits appended
  int length = 0;
};

// The fixed Huffman codes (RFC 1951, 3.2.6) of the 288 literal/length symbols.
std::array<Code, 288> make_literal_codes() {
  std::array<Code, 288> codes{};
  for (uint32_t s = 0; s < 288; ++s) {
    uint32_t code;
    int length;
    if (s < 144) {
      code = 0x30 + s, length = 8;
    } else if (s < 256) {
      code = 0x190 + (s - 144), length = 9;
    } else if (s < 280) {
      code = s - 256, length = 7;
    } else {
      code = 0xC0 + (s - 280), length = 8;
    }
    codes[s] = Code{reversed(code, length), length};
  }
  return codes;
}

// Lengths 3..258: their symbol's code followed by the extra bits.
std::array<Code, kMaxMatch + 1> make_length_codes(const std::array<Code, 288>& literal) {
  static constexpr uint16_t kBase[29] = {3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                         15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                         67, 83, 99, 115, 131, 163, 195, 227, 258};
  static constexpr uint8_t kExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                         2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
  std::array<Code, kMaxMatch + 1> codes{};
  for (size_t len = 3; len <= kMaxMatch; ++len) {
    int k = 28;
    while (kBase[k] > len) --k;
    const Code& sym = literal[static_cast<size_t>(257 + k)];
    codes[len] = Code{sym.bits | (static_cast<uint32_t>(len - kBase[k]) << sym.length),
                      sym.length + kExtra[k]};
  }
  return codes;
}

// A distance's fixed 5-bit code followed by its extra bits.
Code distance_code(size_t distance) {
  assert(distance >= 1 && distance <= kMaxDistance);
  uint32_t base = 1;
  for (uint32_t symbol = 0; symbol < 30; ++symbol) {
    const int extra = symbol < 4 ? 0 : static_cast<int>(symbol / 2 - 1);
    const uint32_t next = base + (1u << extra);
    if (distance < next) {
      return Code{reversed(symbol, 5) | (static_cast<uint32_t>(distance - base) << 5), 5 + extra};
    }
    base = next;
  }
  return Code{};
}

const std::array<Code, 288>& literal_codes() {
  static const std::array<Code, 288> codes = make_literal_codes();
  return codes;
}
const std::array<Code, kMaxMatch + 1>& length_codes() {
  static const std::array<Code, kMaxMatch + 1> codes = make_length_codes(literal_codes());
  return codes;
}

// How many bytes from a and b agree, up to `limit`, a word at a time.
size_t common_prefix(const uint8_t* a, const uint8_t* b, size_t limit) {
  size_t n = 0;
  while (n + 8 <= limit) {
    uint64_t x, y;
    std::memcpy(&x, a + n, 8);
    std::memcpy(&y, b + n, 8);
    if (x != y) return n + static_cast<size_t>(__builtin_ctzll(x ^ y) / 8);  // little-endian
    n += 8;
  }
  while (n < limit && a[n] == b[n]) ++n;
  return n;
}

struct Band {
  int first_row = 0, rows = 0;
  bool last = false;
  std::vector<uint8_t> out;
  uLong adler = 1;
};

// One band's rows as one fixed-Huffman deflate block: each byte a literal, or a match
// with the row above (distance `stride`) or with the pixel before (distance
// `pixel_bytes`), whichever is longer.
class BandEncoder {
 public:
  BandEncoder(size_t stride, size_t pixel_bytes, std::vector<uint8_t>* out)
      : stride_(stride),
        pixel_bytes_(pixel_bytes),
        can_look_up_(stride <= kMaxDistance),
        up_(can_look_up_ ? distance_code(stride) : Code{}),
        run_(distance_code(pixel_bytes)),
        bits_(out) {}

  void begin(bool last) {
    bits_.put(last ? 1u : 0u, 1);  // BFINAL
    bits_.put(1u, 2);              // BTYPE 01: fixed Huffman codes
  }

  // A row equal to the row above: long matches (literals when the row above is too far).
  void repeated_row(const std::vector<uint8_t>& current) {
    if (!can_look_up_) return row(current, current, false);
    for (size_t done = 0; done < stride_;) {
      const size_t n = std::min(kMaxMatch, stride_ - done);
      if (n >= 3) {
        put_match(n, up_);
      } else {
        for (size_t k = 0; k < n; ++k) put_literal(current[done + k]);
      }
      done += n;
    }
  }

  // Any row: the longer of the match with the row above and with the pixel before.
  void row(const std::vector<uint8_t>& current, const std::vector<uint8_t>& previous,
           bool has_previous) {
    for (size_t j = 0; j < stride_;) {
      const size_t limit = std::min(kMaxMatch, stride_ - j);
      const size_t up_length =
          has_previous && can_look_up_ ? common_prefix(&current[j], &previous[j], limit) : 0;
      const size_t run_length =
          j >= 1 + pixel_bytes_ ? common_prefix(&current[j], &current[j - pixel_bytes_], limit) : 0;
      if (run_length >= 3 && run_length >= up_length) {
        put_match(run_length, run_);
        j += run_length;
      } else if (up_length >= 3) {
        put_match(up_length, up_);
        j += up_length;
      } else {
        put_literal(current[j]);
        ++j;
      }
    }
  }

  // The end of the block; unless it is the last, an empty stored block (a zlib sync
  // flush) so that the next band starts on a byte boundary.
  void end(bool last, std::vector<uint8_t>* out) {
    put_literal(256);  // end of block
    if (!last) {
      bits_.put(0u, 3);
      bits_.align();
      static constexpr uint8_t kEmptyStored[4] = {0x00, 0x00, 0xFF, 0xFF};  // LEN 0, NLEN ~0
      out->insert(out->end(), kEmptyStored, kEmptyStored + 4);
    } else {
      bits_.align();
    }
  }

 private:
  void put_literal(size_t symbol) { bits_.put(literal_[symbol].bits, literal_[symbol].length); }
  void put_match(size_t length, const Code& distance) {
    bits_.put(lengths_[length].bits, lengths_[length].length);
    bits_.put(distance.bits, distance.length);
  }

  const std::array<Code, 288>& literal_ = literal_codes();
  const std::array<Code, kMaxMatch + 1>& lengths_ = length_codes();
  size_t stride_, pixel_bytes_;
  bool can_look_up_;
  Code up_, run_;
  BitWriter bits_;
};

void encode_band(const FilteredRows& source, size_t stride, size_t pixel_bytes, Band* band) {
  std::vector<uint8_t> previous(stride), current(stride);
  bool has_previous = band->first_row > 0;
  if (has_previous) source.fill(band->first_row - 1, previous.data());
  uLong previous_adler = 0;
  bool previous_adler_known = false;

  band->out.reserve(stride * static_cast<size_t>(band->rows) / 16 + 64);
  BandEncoder encoder(stride, pixel_bytes, &band->out);
  encoder.begin(band->last);
  for (int r = 0; r < band->rows; ++r) {
    const int y = band->first_row + r;
    const bool same_as_above = has_previous && source.same_as_previous(y);
    if (same_as_above) {
      std::memcpy(current.data(), previous.data(), stride);
      encoder.repeated_row(current);
    } else {
      source.fill(y, current.data());
      encoder.row(current, previous, has_previous);
    }
    // Adler-32 row by row; a repeated row reuses the row above's sum (adler32_combine is O(1)).
    const uLong row_adler = same_as_above && previous_adler_known
                                ? previous_adler
                                : adler32(1L, current.data(), static_cast<uInt>(stride));
    band->adler = adler32_combine(band->adler, row_adler, static_cast<z_off_t>(stride));
    previous_adler = row_adler;
    previous_adler_known = true;
    std::swap(previous, current);
    has_previous = true;
  }
  encoder.end(band->last, &band->out);
}

}  // namespace

DeflatedRows deflate_rows(int height, size_t stride, size_t pixel_bytes, const FilteredRows& rows,
                          unsigned threads) {
  assert(height >= 1 && stride >= 2 && pixel_bytes >= 1 && pixel_bytes < stride);
  const int rows_per_band = static_cast<int>(std::max<size_t>(1, kBandBytes / stride));
  std::vector<Band> bands;
  for (int y = 0; y < height; y += rows_per_band) {
    Band b;
    b.first_row = y;
    b.rows = std::min(rows_per_band, height - y);
    bands.push_back(std::move(b));
  }
  bands.back().last = true;

  std::atomic<size_t> next{0};
  const auto work = [&] {
    for (size_t i; (i = next.fetch_add(1)) < bands.size();) {
      encode_band(rows, stride, pixel_bytes, &bands[i]);
    }
  };
  threads = std::clamp<unsigned>(threads, 1, static_cast<unsigned>(bands.size()));
  std::vector<std::thread> helpers;
  for (unsigned t = 1; t < threads; ++t) helpers.emplace_back(work);
  work();
  for (std::thread& t : helpers) t.join();

  DeflatedRows out;
  uLong adler = 1;
  for (Band& b : bands) {
    adler = adler32_combine(adler, b.adler, static_cast<z_off_t>(stride) * b.rows);
    out.bands.push_back(std::move(b.out));
  }
  out.adler = static_cast<uint32_t>(adler);
  return out;
}

}  // namespace loopscope

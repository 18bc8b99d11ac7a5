#pragma once
// A deflate encoder (RFC 1951) specialised for images, behind the PNG writer
// (render/png/png_io.h). Deflating with zlib at level 1 took 90% of a figure's time; a
// figure's or a frame's rows mostly repeat the row above or the previous pixel, so this
// encoder looks only there: at each byte it takes the longer of the match with the row
// above (distance = stride) and the run from the previous pixel (distance = bytes a pixel,
// preferred on a tie: its distance code is shorter), else a literal; a row equal to the one
// above costs a memcmp. Codes are deflate's fixed Huffman codes. For a 1600x1000 boxplot
// the file was 1.45x libpng's at zlib level 1 (118 KB against 81 KB), written in half the
// CPU time on one thread (4 ms against 9), and the bands below share it out over cores.
//
// Rows are deflated in bands that can run on different threads: each band is one block
// ending on a byte boundary (an empty stored block, as a zlib sync flush does), so the
// bands' outputs concatenate into one stream, and a band may refer to the rows before it.
// The output depends only on the rows, never on the number of threads.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace loopscope {

// The rows to deflate, filtered (each starts with its filter byte), `stride` bytes each.
struct FilteredRows {
  std::function<void(int y, uint8_t* out)> fill;
  // Whether row y (> 0) equals row y - 1, checked on the source pixels: a repeated row is
  // neither converted nor searched.
  std::function<bool(int y)> same_as_previous;
};

struct DeflatedRows {
  std::vector<std::vector<uint8_t>> bands;  // concatenated: one raw deflate stream
  uint32_t adler = 1;                       // Adler-32 of all the rows (for the zlib trailer)
};

// REQUIRES: height >= 1, stride >= 2, 1 <= pixel_bytes < stride.
DeflatedRows deflate_rows(int height, size_t stride, size_t pixel_bytes, const FilteredRows& rows,
                          unsigned threads);

}  // namespace loopscope

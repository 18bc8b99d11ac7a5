#pragma once
// The sizes shared by every chart, in points. One place, so all figures of the paper look
// alike; colours live in render/draw/palette.h.

namespace loopscope {

struct ChartStyle {
  double title_size = 12.5;  // bold
  double label_size = 10.5;  // axis titles
  double tick_size = 9.0;    // tick labels and legend entries
  double note_size = 8.0;    // second lines under tick labels (n = ...)
  double margin = 10.0;      // around the whole figure
  double gap = 5.0;          // between a label and what it labels
  double tick_length = 4.0;
  double axis_width = 0.9;
  double grid_width = 0.6;
  int y_ticks = 6;            // about this many y ticks
  double top_padding = 0.04;  // of the data range, above the highest point
};

}  // namespace loopscope

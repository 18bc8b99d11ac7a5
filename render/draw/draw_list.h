#pragma once
// A picture as plain data: a page size and a list of primitives in drawing order.
// Builders (charts, and later the network scene) fill one; rasterizers (Cairo now, OpenGL
// later) consume it. It knows nothing of any backend, so tests can compare draw lists
// exactly and backends can be swapped (Dear ImGui's ImDrawData).
//
// Units are points (1/72 inch), origin at the top-left, y growing downwards. A rasterizer
// maps a point to `scale` pixels (dpi / 72).

#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace loopscope {

struct Color {
  uint8_t r = 0, g = 0, b = 0, a = 255;  // straight (not premultiplied) alpha

  static constexpr Color rgb(uint32_t hex) {
    return Color{static_cast<uint8_t>(hex >> 16), static_cast<uint8_t>(hex >> 8),
                 static_cast<uint8_t>(hex), 255};
  }
  constexpr Color with_alpha(uint8_t alpha) const { return Color{r, g, b, alpha}; }
  constexpr bool visible() const { return a != 0; }
  bool operator==(const Color&) const = default;
};

constexpr Color kNoColor{0, 0, 0, 0};  // "no fill" / "no stroke"

struct Point {
  double x = 0.0, y = 0.0;
  bool operator==(const Point&) const = default;
};

struct Rect {
  double x = 0.0, y = 0.0, width = 0.0, height = 0.0;
  double right() const { return x + width; }
  double bottom() const { return y + height; }
  bool operator==(const Rect&) const = default;
};

struct Stroke {
  Color color = kNoColor;    // kNoColor: not stroked
  double width = 1.0;        // points
  std::vector<double> dash;  // on/off lengths in points; empty: solid
  bool round_caps = false;   // round caps and joins instead of butt caps and miter joins
  bool operator==(const Stroke&) const = default;
};

// An open polyline or a closed polygon.
struct PathShape {
  std::vector<Point> points;
  bool closed = false;
  Color fill = kNoColor;  // closed paths only
  Stroke stroke;
  // Axis-aligned edges fall on whole device pixels (crisp grid lines and boxes); a
  // rasterizer that cannot snap may ignore it.
  bool snap = false;
  bool operator==(const PathShape&) const = default;
};

struct RectShape {
  Rect rect;
  Color fill = kNoColor;
  Stroke stroke;
  bool snap = false;
  bool operator==(const RectShape&) const = default;
};

struct CircleShape {
  Point center;
  double radius = 1.0;
  Color fill = kNoColor;
  Stroke stroke;
  bool operator==(const CircleShape&) const = default;
};

// A fading trail: an open polyline whose pieces each have their own opaque colour, drawn
// piece by piece, oldest first, each a round-capped line of `width`. The same as a
// PathShape a piece, as one shape: a city frame has 170,000 pieces.
struct TrailShape {
  std::vector<Point> points;  // a piece from each point to the next
  std::vector<Color> colors;  // a colour a piece: points.size() - 1 of them
  double width = 1.0;         // points
  bool operator==(const TrailShape&) const = default;
};

enum class FontWeight : uint8_t { kRegular, kBold };
enum class HAlign : uint8_t { kLeft, kCenter, kRight };
// kTop: the top of the capitals at `position`; kMiddle: the middle of the capitals;
// kBaseline; kBottom: the bottom of the descenders.
enum class VAlign : uint8_t { kTop, kMiddle, kBaseline, kBottom };

// One line of UTF-8 text in the bundled font.
struct TextShape {
  std::string text;
  Point position;
  double size = 10.0;  // points
  FontWeight weight = FontWeight::kRegular;
  Color color{0, 0, 0, 255};
  HAlign halign = HAlign::kLeft;
  VAlign valign = VAlign::kBaseline;
  double rotation_deg = 0.0;  // counter-clockwise about `position`; anchors apply before it
  bool operator==(const TextShape&) const = default;
};

// A TextShape in one expression: what, where, how big, in which colour, anchored how.
inline TextShape text_shape(std::string text, Point at, double size, Color color,
                            HAlign h = HAlign::kLeft, VAlign v = VAlign::kBaseline,
                            FontWeight weight = FontWeight::kRegular) {
  TextShape t;
  t.text = std::move(text);
  t.position = at;
  t.size = size;
  t.weight = weight;
  t.color = color;
  t.halign = h;
  t.valign = v;
  return t;
}

// Clips what follows to `rect` (intersected with any enclosing clip) until the matching
// PopClip.
struct PushClip {
  Rect rect;
  bool operator==(const PushClip&) const = default;
};
struct PopClip {
  bool operator==(const PopClip&) const = default;
};

using DrawCommand =
    std::variant<PathShape, RectShape, CircleShape, TextShape, PushClip, PopClip, TrailShape>;

struct DrawList {
  double width = 576.0;  // page size in points (8 x 5 inches by default)
  double height = 360.0;
  Color background{255, 255, 255, 255};  // kNoColor: transparent
  std::vector<DrawCommand> commands;

  // Constructs the command in place (also sidesteps a GCC 12 -Wmaybe-uninitialized false
  // positive on moving a whole variant).
  template <typename Shape>
  void add(Shape&& shape) {
    commands.emplace_back(std::forward<Shape>(shape));
  }
  bool operator==(const DrawList&) const = default;
};

// Helpers for the common shapes.
inline Stroke solid_stroke(Color color, double width, bool round_caps = false) {
  Stroke s;
  s.color = color;
  s.width = width;
  s.round_caps = round_caps;
  return s;
}

inline PathShape line_shape(Point a, Point b, Stroke stroke, bool snap = false) {
  PathShape p;
  p.points = {a, b};
  p.stroke = std::move(stroke);
  p.snap = snap;
  return p;
}

}  // namespace loopscope

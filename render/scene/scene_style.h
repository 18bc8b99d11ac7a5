#pragma once
// How a network scene looks: colours and sizes in one place, for frames and the paper's
// figures alike. Sizes are in `unit`s so that one style serves any frame size: a page
// point is `unit` times the number given here.
//
// Colours are Okabe and Ito's colourblind-safe palette (render/draw/palette.h). Obstacles are
// its vermillion ("red"), so vehicles never are; intersections are a pale blue, as in the
// paper's Figure 2.

#include <vector>

#include "render/draw/draw_list.h"
#include "render/draw/palette.h"

namespace loopscope {

struct SceneStyle {
  double unit = 1.0;  // points a style unit

  Color background{255, 255, 255, 255};
  Color road = Color::rgb(0xC3C9D1);
  double road_width = 2.2;
  Color node = Color::rgb(0x7FAFD6);  // the palette's blue, lightened
  double node_radius = 2.8;
  // An active obstacle is a no-entry sign: a red disc with a white bar, told from the
  // orange vehicles by its shape as well as its colour.
  Color obstacle = okabe_ito::kVermillion;
  Color obstacle_edge = Color::rgb(0x7A2E00);
  Color obstacle_bar = Color::rgb(0xFFFFFF);
  double obstacle_radius = 6.5;
  Color cleared_obstacle = Color::rgb(0xEDB48A);  // a ring: it was there
  double cleared_width = 1.6;

  double vehicle_length = 12.5;  // the arrow, tip to tail, pointing along the heading
  double vehicle_width = 9.0;
  Color vehicle_edge = Color::rgb(0x1A1A1A);
  double vehicle_edge_width = 0.8;
  Color muted_vehicle = Color::rgb(0xC2C2C2);  // vehicles not in focus, when muted

  double trail_width = 3.2;
  double trail_oldest = 0.88;  // the oldest end of a trail: this far mixed to white
  double trajectory_width = 1.8;
  double route_width = 2.0;  // the planned route, dashed
  std::vector<double> route_dash{5.0, 3.5};
  double memory_radius = 9.5;  // rings round the nodes a vehicle remembers
  double memory_width = 1.6;
  double memory_faded = 0.85;  // a decaying entry about to be forgotten: this far to white
  std::vector<double> false_dash{2.0, 2.0};  // rings of false reports (in memory and on the map)
  // A node an attacker reported: a dashed ring in the palette's reddish purple, so it is
  // never mistaken for a real obstacle's red disc.
  Color false_obstacle = okabe_ito::kReddishPurple;
  double false_obstacle_width = 1.6;

  double label_size = 8.0;
  Color label = Color::rgb(0x333333);
  double hud_size = 11.0;
  double hud_small_size = 9.0;
  Color hud_text = Color::rgb(0x222222);
  Color hud_muted = Color::rgb(0x555555);
  Color hud_panel = Color{255, 255, 255, 235};
  Color hud_rule = Color::rgb(0xD8D8D8);

  double u(double size) const { return size * unit; }
  bool operator==(const SceneStyle&) const = default;
};

// The style for a page of `width` x `height` points: the unit grows with the short side,
// 1 for a 540-point one, never below 0.5 (so tiny test frames keep visible strokes).
SceneStyle scene_style_for_page(double width, double height);

// The style of a dense map's marks (docs/rendering.md, "Dense maps"). On a city network a
// road on the page can be shorter than a vehicle's arrow, and the marks at full size hide
// the roads under a carpet of arrows. So roads, intersections, vehicles, trails,
// trajectories and routes shrink with `road_pt`, a typical road's length on the page
// (points), until an arrow is at most half of it, but never below a fifth of their size;
// below half size an arrow has no edge (it would be more edge than arrow). Obstacles,
// cleared obstacles, memories, false reports and text keep their size: they are the few
// marks a reader looks for. A map whose roads are long enough keeps `style` as it is.
SceneStyle style_for_road_length(const SceneStyle& style, double road_pt);

// Vehicle i's colour: the palette's five hues that are neither vermillion nor too pale
// (orange, sky blue, bluish green, reddish purple, blue), each in three shades: fifteen
// colours, repeating from vehicle 15 on (vehicle labels tell those apart).
Color vehicle_color(int vehicle);

// The two highlighted vehicles of Figure 4, orange and reddish purple as in the paper.
constexpr Color kHighlightColors[2] = {okabe_ito::kOrange, okabe_ito::kReddishPurple};

}  // namespace loopscope

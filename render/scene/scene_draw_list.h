#pragma once
// A scene seen through a camera, as draw-list shapes: the map layer (roads, nodes,
// obstacles, memories, trails, routes, vehicles) and, apart from it, the labels. Frames
// drawn with GL put the map in one list for GL and the labels in another for Cairo
// (render/frames/frame.h); Cairo and the figures append both to one list.

#include "render/draw/draw_list.h"
#include "render/scene/camera.h"
#include "render/scene/scene.h"
#include "render/scene/scene_style.h"

namespace loopscope {

// Appends the map layer, clipped to the camera's viewport. Shapes only, no text. It is
// PushClip, append_map_base, append_map_over_base, PopClip.
void append_scene_map(const Scene& scene, const Camera& camera, const SceneStyle& style,
                      DrawList* out);

// The map's base, unclipped: every road, the cleared obstacles' rings and the node discs
// (but those under an active obstacle). It depends only on the network, the camera, the
// style and the obstacles' states, so a sequence of frames can draw it once and draw over
// it (render/frames/frame.h).
void append_map_base(const Scene& scene, const Camera& camera, const SceneStyle& style,
                     DrawList* out);
// The rest of the map, unclipped, drawn over the base: false reports, memories, active
// obstacles, trails, routes and vehicles.
void append_map_over_base(const Scene& scene, const Camera& camera, const SceneStyle& style,
                          DrawList* out);

// Appends the node and vehicle labels the scene asks for, clipped to the viewport.
void append_scene_labels(const Scene& scene, const Camera& camera, const SceneStyle& style,
                         DrawList* out);

// The arrow a vehicle is drawn as, centred on `at` and pointing along `heading` (radians,
// counter-clockwise from east, as in the scene; the page's y grows downwards).
// An active obstacle at `at`: a no-entry sign of radius `radius`.
void append_obstacle(Point at, double radius, const SceneStyle& style, DrawList* out);

PathShape vehicle_arrow(Point at, double heading, double length, double width, Color fill,
                        Stroke edge);

}  // namespace loopscope

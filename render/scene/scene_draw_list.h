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

// Appends the map layer, clipped to the camera's viewport. Shapes only, no text.
void append_scene_map(const Scene& scene, const Camera& camera, const SceneStyle& style,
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

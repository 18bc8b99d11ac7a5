#pragma once
// Where a vehicle drove over a stretch of time, read off the timeline's segments: the
// trails of frames and the trajectories of Figure 2.

#include <vector>

#include "replay/timeline.h"

namespace loopscope {

struct PathPoint {
  double x = 0.0, y = 0.0;  // metres
  double t = 0.0;           // when the vehicle was there
  bool operator==(const PathPoint&) const = default;
};

// The polyline vehicle `vehicle` drove during [t0, t1]: its position at t0 (or when it
// departed, if later), every node it reached in between, and its position at t1 (or where
// it finished). Moving stretches longer than `max_step_s` are cut into pieces of at most
// that long (> 0; infinity: no cuts), so a trail can fade smoothly along one long arc.
// Standing still adds no points. Empty before departure. Reuses out's buffer.
void vehicle_path(const Timeline& timeline, int vehicle, double t0, double t1, double max_step_s,
                  std::vector<PathPoint>* out);

}  // namespace loopscope

#include "replay/loop_window.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

namespace loopscope {

int clearest_loop_episode(std::span<const LoopEpisode> episodes, int vehicle) {
  int best = -1;
  // Larger is clearer; ties go to the earlier start, then the lower vehicle.
  const auto key = [](const LoopEpisode& e) {
    return std::make_tuple(e.oscillation(), e.cycles, e.encounters, -e.start_s, -e.vehicle);
  };
  for (size_t k = 0; k < episodes.size(); ++k) {
    if (vehicle >= 0 && episodes[k].vehicle != vehicle) continue;
    if (best < 0 || key(episodes[k]) > key(episodes[static_cast<size_t>(best)])) {
      best = static_cast<int>(k);
    }
  }
  return best;
}

LoopWindow loop_window(const Timeline& timeline, const LoopEpisode& episode,
                       const LoopWindowOptions& options) {
  LoopWindow w;
  w.episode = episode;
  const double end = timeline.end_s();
  w.from_s = std::max(0.0, episode.start_s - std::max(0.0, options.lead_s));
  // Walk the episode's encounters (the vehicle's blocked segments from its start to its
  // end) until the return to the first obstacle that completes the cycles asked for.
  const int want = std::max(1, options.cycles);
  double left_last = episode.end_s;
  const int first = episode.obstacles.empty() ? -1 : episode.obstacles.front();
  for (const Segment& s : timeline.segments(episode.vehicle)) {
    if (s.kind != VehiclePhase::kBlocked || s.t0 < episode.start_s || s.t0 > episode.end_s) {
      continue;
    }
    if (!w.encounters_s.empty() && s.to == first) ++w.cycles;
    w.encounters_s.push_back(s.t0);
    left_last = std::isinf(s.t1) ? end : s.t1;
    if (w.cycles == want) break;
  }
  w.to_s = std::min(end, left_last + std::max(0.0, options.tail_s));
  w.to_s = std::max(w.to_s, w.from_s);
  return w;
}

Status choose_loop_window(const Timeline& timeline, const LoopWindowOptions& options,
                          LoopWindow* out) {
  if (options.vehicle >= timeline.vehicle_count()) {
    return Status::NotFound(timeline.path() + ": no vehicle " + std::to_string(options.vehicle) +
                            " (" + std::to_string(timeline.vehicle_count()) + " vehicles)");
  }
  const std::vector<LoopEpisode> episodes = find_loops(timeline);
  const int k = clearest_loop_episode(episodes, options.vehicle);
  if (k < 0) {
    if (options.vehicle >= 0) {
      return Status::NotFound(timeline.path() + ": vehicle " + std::to_string(options.vehicle) +
                              " never loops (" + std::to_string(episodes.size()) +
                              " loop episodes in all)");
    }
    return Status::NotFound(timeline.path() +
                            ": no routing loop (no vehicle is blocked twice at one obstacle)");
  }
  *out = loop_window(timeline, episodes[static_cast<size_t>(k)], options);
  return Status::Ok();
}

}  // namespace loopscope

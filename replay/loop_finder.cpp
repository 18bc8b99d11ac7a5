#include "replay/loop_finder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace loopscope {

namespace {

struct Encounter {
  int node;
  double t0, t1;
  bool repeat;
};

LoopEpisode make_episode(int vehicle, const std::vector<Encounter>& enc, size_t first, size_t last,
                         double end_of_trace) {
  LoopEpisode ep;
  ep.vehicle = vehicle;
  ep.start_s = enc[first].t0;
  const double left = enc[last].t1;
  ep.end_s = std::isinf(left) ? end_of_trace : left;
  for (size_t k = first; k <= last; ++k) {
    if (std::find(ep.obstacles.begin(), ep.obstacles.end(), enc[k].node) == ep.obstacles.end()) {
      ep.obstacles.push_back(enc[k].node);
    }
    ++ep.encounters;
    if (enc[k].repeat) ++ep.repeat_encounters;
    if (k > first && enc[k].node == enc[first].node) ++ep.cycles;
  }
  return ep;
}

}  // namespace

std::vector<LoopEpisode> find_loops(const Timeline& timeline) {
  std::vector<LoopEpisode> out;
  std::vector<Encounter> enc;
  std::vector<std::pair<size_t, size_t>> cycles;  // [previous encounter, repeat] of a node
  for (int i = 0; i < timeline.vehicle_count(); ++i) {
    enc.clear();
    cycles.clear();
    std::map<int, size_t> last_seen;  // node -> index of its latest encounter
    for (const Segment& s : timeline.segments(i)) {
      if (s.kind != VehiclePhase::kBlocked) continue;
      const size_t k = enc.size();
      auto [it, first_time] = last_seen.try_emplace(s.to, k);
      enc.push_back({s.to, s.t0, s.t1, !first_time});
      if (!first_time) {
        cycles.emplace_back(it->second, k);
        it->second = k;
      }
    }
    // Overlapping or touching cycles are one episode.
    std::sort(cycles.begin(), cycles.end());
    for (size_t c = 0; c < cycles.size();) {
      const size_t first = cycles[c].first;
      size_t last = cycles[c].second;
      for (++c; c < cycles.size() && cycles[c].first <= last; ++c) {
        last = std::max(last, cycles[c].second);
      }
      out.push_back(make_episode(i, enc, first, last, timeline.end_s()));
    }
  }
  return out;
}

}  // namespace loopscope

#include "sim/metrics.h"

namespace loopscope {

void compute_run_means(RunMetrics* run) {
  const auto& v = run->vehicles;
  double travel = 0, wait = 0, recalc = 0, enc = 0, rep = 0, back = 0, dist = 0, done = 0;
  double detour = 0, fooled = 0;
  for (const VehicleMetrics& m : v) {
    travel += m.travel_s;
    wait += m.wait_s;
    recalc += m.recalculations;
    enc += m.encounters;
    rep += m.repeat_encounters;
    back += m.backtracks;
    dist += m.distance_m;
    done += m.finished ? 1 : 0;
    detour += m.detour_s;
    fooled += m.false_avoidances;
  }
  const double n = v.empty() ? 1.0 : static_cast<double>(v.size());
  run->mean_travel_s = travel / n;
  run->mean_wait_s = wait / n;
  run->mean_recalculations = recalc / n;
  run->mean_encounters = enc / n;
  run->mean_repeat_encounters = rep / n;
  run->mean_backtracks = back / n;
  run->mean_distance_m = dist / n;
  run->mean_detour_s = detour / n;
  run->mean_false_avoidances = fooled / n;
  run->success_rate = v.empty() ? 0.0 : done / n;
  run->message_bytes = run->messages * kMessageBytes;
}

}  // namespace loopscope

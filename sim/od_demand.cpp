#include "sim/od_demand.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "sim/components.h"
#include "sim/rng.h"

namespace loopscope {

Status OdDemand::create(const Network& network, std::vector<OdWeight> pairs, OdDemand* out) {
  return create(network, std::move(pairs), trip_endpoint_flags(network), out);
}

Status OdDemand::create(const Network& network, std::vector<OdWeight> pairs,
                        std::span<const char> endpoint, OdDemand* out) {
  const int n = network.node_count();
  OdDemand demand;
  for (size_t i = 0; i < pairs.size(); ++i) {
    const OdWeight& p = pairs[i];
    if (p.source < 0 || p.source >= n || p.destination < 0 || p.destination >= n) {
      return Status::InvalidArgument("demand pair " + std::to_string(i) + ": node out of range (" +
                                     std::to_string(n) + " nodes)");
    }
    if (!std::isfinite(p.flow) || !(p.flow > 0)) {
      return Status::InvalidArgument("demand pair " + std::to_string(i) +
                                     ": flow must be a finite number > 0");
    }
    if (p.source == p.destination) continue;
    if (!endpoint[static_cast<size_t>(p.source)] || !endpoint[static_cast<size_t>(p.destination)]) {
      continue;
    }
    demand.pairs_.push_back(p);
    demand.cumulative_.push_back(demand.total_flow() + p.flow);
  }
  if (demand.pairs_.empty()) {
    return Status::InvalidArgument(
        "demand: no origin-destination pair with flow between two distinct nodes of the "
        "network's largest strongly connected component");
  }
  *out = std::move(demand);
  return Status::Ok();
}

const OdWeight& OdDemand::pick(double u) const {
  const double target = u * total_flow();
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), target);
  const size_t k = std::min(static_cast<size_t>(it - cumulative_.begin()), pairs_.size() - 1);
  return pairs_[k];
}

std::vector<VehicleSpec> draw_od_vehicles(const OdDemand& demand, int count, double max_depart_s,
                                          uint64_t seed) {
  Rng rng(seed);
  return draw_od_vehicles(demand, count, max_depart_s, &rng);
}

std::vector<VehicleSpec> draw_od_vehicles(const OdDemand& demand, int count, double max_depart_s,
                                          Rng* rng) {
  std::vector<VehicleSpec> vehicles;
  vehicles.reserve(static_cast<size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i) {
    const OdWeight& pair = demand.pick(rng->uniform01());
    const double depart = rng->uniform(0.0, max_depart_s);
    vehicles.push_back({pair.source, pair.destination, depart});
  }
  return vehicles;
}

}  // namespace loopscope

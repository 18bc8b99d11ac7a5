#pragma once
// Trips drawn from an origin-destination demand table in proportion to its flows (the
// `--pattern od` of docs/model.md): what a TNTP trip table (sim/io/tntp.h) says about where a
// city's vehicles go. Zones are nodes; a flow between two zones of which either is no trip
// endpoint (sim/components.h trip_endpoint_flags: outside the largest strongly connected
// component, or a zone not joined to it), or from a zone to itself, is left out, so every
// trip drawn can be completed (docs/model.md, "Network").

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sim/base/status.h"
#include "sim/network.h"
#include "sim/rng.h"
#include "sim/scenario.h"

namespace loopscope {

// The pairs trips are drawn from, with their cumulative flows.
class OdDemand {
 public:
  // `pairs` by node index (zone z of a TNTP table is the node with id "z"). Pairs with an end
  // that is no trip endpoint, or with source == destination, are dropped.
  // Errors: an index out of range, a flow not finite and > 0 (InvalidArgument), no pair left.
  static Status create(const Network& network, std::vector<OdWeight> pairs, OdDemand* out);
  // The same with the network's trip_endpoint_flags already at hand (one per node).
  static Status create(const Network& network, std::vector<OdWeight> pairs,
                       std::span<const char> endpoint, OdDemand* out);

  const std::vector<OdWeight>& pairs() const { return pairs_; }
  double total_flow() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  // The pair a uniform draw u in [0, 1) falls on: the first whose cumulative flow exceeds
  // u times the total.
  const OdWeight& pick(double u) const;

 private:
  std::vector<OdWeight> pairs_;
  std::vector<double> cumulative_;
};

// `count` vehicles: each a pair drawn in proportion to its flow, and a departure uniform in
// [0, max_depart_s], from one stream of Rng(seed) (sim/rng.h), two draws a vehicle in that
// order. Same seed, same trips, on any machine.
std::vector<VehicleSpec> draw_od_vehicles(const OdDemand& demand, int count, double max_depart_s,
                                          uint64_t seed);
// The same draws from a stream the caller holds (generate_scenario's), which they advance.
std::vector<VehicleSpec> draw_od_vehicles(const OdDemand& demand, int count, double max_depart_s,
                                          Rng* rng);

}  // namespace loopscope

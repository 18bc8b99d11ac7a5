#pragma once
// OpenStreetMap data to a road network (`loopscope network import`, docs/model.md
// "Network"): the roads of an .osm, .osm.bz2 or .osm.pbf file (libosmium), as OSMnx 1.2.3 builds
// its graphs:
//  1. the ways the filter takes (sim/io/osm_roads.h), consecutive repeated nodes dropped, a
//     node the file does not have splitting its way; each pair of consecutive nodes an arc,
//     both ways unless the way is one-way;
//  2. the largest strongly connected component (every trip can be completed there), or the
//     largest weakly connected one (OSMnx's choice), or everything;
//  3. coordinates projected from longitude, latitude to the UTM zone of the centre
//     (sim/io/projection.h);
//  4. simplified as OSMnx's simplify_graph(strict=True) does: nodes that are no
//     intersection (exactly two neighbours and two or four arcs, in and out) go, each chain
//     between two kept nodes becomes one arc whose shape is the chain, of the chain's length
//     and travel time (each piece at its way's speed); rings with no kept node go.
// Nodes are the kept OSM nodes by ascending id ("id" = the OSM id); arcs are sorted by (tail,
// head, first OSM way, shape length). An arc of length 0 gets kMinImportArcSeconds.
//
// A file that cannot be read whole (a truncated or corrupt PBF, bad XML) is refused:
// "city.osm.pbf: not a complete OSM file (PBF error: ...)", and nothing is produced.

#include <cstdint>
#include <string>

#include "sim/base/status.h"
#include "sim/io/osm_roads.h"
#include "sim/network.h"

namespace loopscope {

inline constexpr double kMinImportArcSeconds = 0.01;

enum class OsmComponent { kLargestStrong, kLargestWeak, kAll };

struct OsmImportOptions {
  OsmWayFilter filter = OsmWayFilter::kDrive;
  OsmComponent component = OsmComponent::kLargestStrong;
};

struct OsmImportReport {
  int64_t osm_nodes = 0;              // in the file
  int64_t osm_ways = 0;               // in the file
  int64_t road_ways = 0;              // taken by the filter
  int64_t missing_refs = 0;           // way nodes the file does not have
  int raw_nodes = 0, raw_arcs = 0;    // before the component and simplification
  int kept_nodes = 0, kept_arcs = 0;  // after the component, before simplification
  int components = 0;                 // strongly (or weakly) connected, before keeping
};

Status import_osm(const std::string& path, const OsmImportOptions& options, Network* out,
                  OsmImportReport* report = nullptr);

}  // namespace loopscope

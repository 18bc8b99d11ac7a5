#pragma once
// Loading and saving road networks: GraphML (what OSMnx exports and the paper persists its
// network in) and the project's JSON form (the trace header's "network" object, TRACE.md).
//
// Every error names the file (or the `name` given for in-memory text), the line and what is
// wrong, e.g. "net.graphml:12: edge 'e3': target 'n99' is not a node". A failed load leaves
// *out untouched.
//
// Arc order, which routing tie-breaks depend on: nodes come in document order; arcs in edge
// (or "arcs" element) order, an undirected GraphML edge and a JSON "two_way" arc giving
// source->target first and target->source right after it. save_graphml pairs every arc with
// the earliest unpaired reverse arc after it of bit-identical travel time; when all arcs pair
// up it writes one undirected edge per pair, in the order of the pair's first arc. So a
// network whose arcs come as (forward, reverse) pairs, as the loaders build them, keeps its
// arc order through a save and a load.

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "sim/network.h"
#include "sim/base/status.h"

namespace loopscope {

struct NetworkLoadOptions {
  // For GraphML edges that have a `length` but neither a travel time nor `speed_kph`.
  double default_speed_kph = 50.0;
};

// Picks the format by content: GraphML starts with '<', the JSON form with '{'.
Status load_network(const std::string& path, Network* out, const NetworkLoadOptions& options = {});
Status load_graphml(const std::string& path, Network* out, const NetworkLoadOptions& options = {});
Status load_network_json(const std::string& path, Network* out);

// The same from memory; `name` stands for the path in messages and names the network when
// the text does not. Safe on any input (fuzzed).
Status parse_graphml(std::string_view text, const std::string& name, Network* out,
                     const NetworkLoadOptions& options = {});
Status parse_network_json(std::string_view text, const std::string& name, Network* out);

// Both write `path + ".tmp"` and rename it over `path`, so `path` never holds a partial file.
// They refuse a network that check_network refuses. Output is deterministic and doubles are
// written in shortest round-trip form, so loading gives back bit-identical x, y and travel_s.
// GraphML: undirected when every arc pairs with a reverse (see above), else directed; keys
// x, y, length (Euclidean metres, left out where that is 0), travel_time, speed_kph.
Status save_graphml(const Network& g, const std::string& path);
// {"format":"loopscope-network","version":1,"name":..,"nodes":[..],"arcs":[..]}, one node or
// arc a line.
Status save_network_json(const Network& g, const std::string& path);

// {"name":..,"nodes":[{"id","x","y"}],"arcs":[{"from":int,"to":int,"travel_s"}]}: the trace
// header's "network" object.
nlohmann::json network_to_json(const Network& g);

}  // namespace loopscope

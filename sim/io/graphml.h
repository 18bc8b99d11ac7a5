#pragma once
// Road networks as GraphML: what OSMnx exports and the paper persists its network in.
//
// Reading: node data x, y; edge data travel_time (or travel_s), else length / speed_kph, else
// length at NetworkLoadOptions::default_speed_kph (docs/model.md, "Network"). Nodes come in
// document order, arcs in edge order, an undirected edge giving source->target first and
// target->source right after it. Every error names the file (or the `name` given for text in
// memory), the line and what is wrong: "net.graphml:12: edge 'e3': target 'n99' is not a
// node". A failed load leaves *out untouched.
//
// Writing pairs every arc with the earliest unpaired reverse arc after it of bit-identical
// travel time; when all arcs pair up it writes one undirected edge per pair, in the order of
// the pair's first arc, else a directed file. So a network whose arcs come as (forward,
// reverse) pairs, as the readers build them, keeps its arc order through a save and a load.

#include <string>
#include <string_view>

#include "sim/base/status.h"
#include "sim/io/network_load_options.h"
#include "sim/network.h"

namespace loopscope {

Status load_graphml(const std::string& path, Network* out, const NetworkLoadOptions& options = {});
// The same from memory; `name` stands for the path in messages and names the network when
// the file does not. Safe on any input (fuzzed).
Status parse_graphml(std::string_view text, const std::string& name, Network* out,
                     const NetworkLoadOptions& options = {});

// Writes `path` atomically (sim/base/file_io.h); refuses a network check_network refuses and
// names and ids with control characters, which XML cannot hold. Deterministic, doubles in
// shortest round-trip form, so a load gives back bit-identical x, y and travel_s. Keys x, y,
// length (Euclidean metres, left out where that is 0), travel_time, speed_kph.
Status save_graphml(const Network& network, const std::string& path);

}  // namespace loopscope

#pragma once
// Road networks in the project's JSON form, "loopscope-network" version 1:
//   {"format":"loopscope-network","version":1,"name":..,"nodes":[{"id","x","y"},..],
//    "arcs":[{"from","to","travel_s","two_way"?},..]}
// the shape of a trace header's "network" too (docs/trace.md), and both are read by the one
// reader here, with the same checks and messages. "format", "version" and "name" are
// optional; node ids are strings (or integers, as OSM ids often are); arc ends are node
// indices or node id strings; a "two_way" arc is source->target and target->source right
// after it. Limits: sim/base/input_limits.h.
//
// A message names where the object is, then the field path: a file's line,
// "net.json:9: arcs[1].travel_s: must be a number > 0 (got -1)", or the member's path,
// "header.network.nodes[3].x: must be a number (got \"20\")". A failed read leaves *out
// untouched.

#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "sim/base/status.h"
#include "sim/network.h"

namespace loopscope {

Status load_network_json(const std::string& path, Network* out);
// The same from memory; `name` stands for the path in messages and names the network when
// the text does not. Safe on any input (fuzzed).
Status parse_network_json(std::string_view text, const std::string& name, Network* out);
// The same through the general reader alone (nlohmann's DOM), never the direct one
// (sim/io/network_json_direct.h), which parse_network_json tries first: what tests and the
// fuzzer compare the direct reader with.
Status parse_network_json_general(std::string_view text, const std::string& name, Network* out);

// The network object of a document already parsed (a trace header's), found at `path` in it
// ("header.network"). Messages start with that path; the caller says where the document is.
// `default_name` names a network without "name". The one place a JSON value crosses from
// replay/ into sim/io: the header is parsed once, and its network read where files are.
Status read_network_json(const nlohmann::json& value, const std::string& path,
                         const std::string& default_name, Network* out);

// Writes `path` atomically (sim/base/file_io.h), one node or arc a line (diffs stay readable
// and error lines point somewhere useful). Refuses a network check_network refuses, and names
// and ids that are not UTF-8, which JSON cannot hold. Doubles in shortest round-trip form, so
// a load gives back bit-identical x, y and travel_s.
Status save_network_json(const Network& network, const std::string& path);

// {"name":..,"nodes":[{"id","x","y"}],"arcs":[{"from":int,"to":int,"travel_s"}]}: a trace
// header's "network" (sim/io/trace_format.cpp) and the body of a saved file.
nlohmann::ordered_json network_to_json(const Network& network);

}  // namespace loopscope

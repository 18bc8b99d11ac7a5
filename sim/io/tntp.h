#pragma once
// Networks and demand in the TNTP format of the Transportation Networks for Research sets
// (docs/model.md, "Network"):
//   X_net.tntp    metadata (<NUMBER OF NODES>, <FIRST THRU NODE>, ... <END OF METADATA>),
//                 then one link a line: init_node term_node capacity length free_flow_time
//                 b power speed toll link_type ;   ('~' starts a comment; a "~ init_node ..."
//                 line names the columns and may reorder them)
//   X_node.tntp   node x y ;   (with or without a header line), read when it is beside
//   X_trips.tntp  "Origin i" then "j : flow;" pairs
//
// A node is its TNTP number (ids "1".."N", index number - 1). Nodes below <FIRST THRU NODE>
// are zone centroids: traffic may start or end there, never pass through (Network's
// no-through flags). Each link is one arc: travel_s = free_flow_time in the time unit (a
// time of 0, as zone connectors have, becomes kMinLinkSeconds, the model needing > 0), its
// length in the length unit is the arc's length. Without a node file every node is at (0, 0).
//
// Errors name file, line and field: "X_net.tntp:12: term_node: node 99 is not a node (24
// nodes)", "X_net.tntp:9: free_flow_time: missing (the line has 4 columns)".

#include <string>
#include <string_view>
#include <vector>

#include "sim/base/status.h"
#include "sim/io/network_load_options.h"
#include "sim/network.h"
#include "sim/od_demand.h"

namespace loopscope {

inline constexpr double kMinLinkSeconds = 0.01;

// Whether `path` names a TNTP network ("..._net.tntp").
bool is_tntp_network_path(const std::string& path);
// X_node.tntp beside X_net.tntp ("" when the path is no _net.tntp).
std::string tntp_node_path(const std::string& net_path);
std::string tntp_trips_path(const std::string& net_path);

// Reads X_net.tntp and, when they exist, X_node.tntp and X_trips.tntp beside it (the trip
// table becomes the network's demand, Network::demand).
Status load_tntp_network(const std::string& net_path, const TntpUnits& units, Network* out);
// The same from memory; empty `node_text` means no node file. Names stand for the paths.
Status parse_tntp_network(std::string_view net_text, const std::string& net_name,
                          std::string_view node_text, const std::string& node_name,
                          const TntpUnits& units, Network* out);

// One origin-destination flow of a trip table, by TNTP zone number.
struct OdFlow {
  int origin = 0;
  int destination = 0;
  double flow = 0.0;  // > 0
};

struct TripTable {
  int zones = 0;              // <NUMBER OF ZONES>
  std::vector<OdFlow> flows;  // in file order; zero flows left out
  double total = 0.0;         // the sum of the flows read
};

Status load_tntp_trips(const std::string& path, TripTable* out);

// A trip table's flows as node pairs for OdDemand (sim/od_demand.h): zone z is the node whose
// id is "z". Errors name the zone that is no node of the network.
Status od_weights_from_trips(const Network& network, const TripTable& trips,
                             std::vector<OdWeight>* out);
Status parse_tntp_trips(std::string_view text, const std::string& name, TripTable* out);

}  // namespace loopscope

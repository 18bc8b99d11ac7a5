#pragma once
// How a network file is read where the file itself does not say: the speed of GraphML edges
// that give only a length, and the units of a TNTP set (docs/model.md, "Network").

#include <string>

#include "sim/base/status.h"

namespace loopscope {

// The units of the TNTP columns loopscope reads (sim/io/tntp.h). The sets do not record
// them; each one's README or header comment does.
struct TntpUnits {
  double seconds_per_time = 60.0;      // free_flow_time: minutes by default
  double metres_per_length = 1.0;      // length: metres by default
  double metres_per_coordinate = 1.0;  // the node file's x, y: metres by default
  bool geographic = false;             // x, y are longitude, latitude degrees: project them
};

// Units by name: time "min", "h", "0.01h", "s"; length "m", "km", "ft", "mi"; coordinates
// those of length or "deg" (longitude, latitude). InvalidArgument names the field and the
// names it takes.
Status parse_tntp_time_unit(const std::string& name, TntpUnits* units);
Status parse_tntp_length_unit(const std::string& name, TntpUnits* units);
Status parse_tntp_coordinate_unit(const std::string& name, TntpUnits* units);

struct NetworkLoadOptions {
  // For GraphML edges that have a `length` but neither a travel time nor `speed_kph`.
  double default_speed_kph = 50.0;
  TntpUnits tntp;
};

}  // namespace loopscope

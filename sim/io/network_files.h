#pragma once
// A network file of any format: a TNTP set by its name ("X_net.tntp", sim/io/tntp.h), the
// others by their content: GraphML starts with '<' (sim/io/graphml.h), the JSON form with
// '{' (sim/io/network_json.h). Errors name the file, line and field whichever reader gives
// them; a failed load leaves *out untouched.

#include <string>

#include "sim/base/status.h"
#include "sim/io/graphml.h"
#include "sim/network.h"

namespace loopscope {

Status load_network(const std::string& path, Network* out, const NetworkLoadOptions& options = {});

}  // namespace loopscope

#pragma once
// A direct reader for the usual shape of a network JSON file (sim/io/network_json.h): the
// one save_network_json writes, read in one pass with no document in between, so a
// 100,000-node file loads in a fraction of a second. It takes only what it can vouch for:
// the members of network_json.h's format with nothing unknown or repeated, strings without
// escapes, arcs after nodes. For anything else, and for any error, it says no and the
// general reader (nlohmann's DOM) reads the text: the one that words every message. What it
// accepts, it reads into the network the general reader would (tests and the fuzzer compare
// the two). Internal to sim/io.

#include <string>
#include <string_view>

#include "sim/network.h"

namespace loopscope {

// True and *out filled when `text` (no byte order mark) is a valid network this reader
// reads whole; `default_name` names a network without "name". False, *out untouched,
// otherwise.
bool read_network_json_direct(std::string_view text, const std::string& default_name, Network* out);

}  // namespace loopscope

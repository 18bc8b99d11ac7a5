// JSON network reader on arbitrary bytes: a Status, never a crash; accepted networks
// are valid, errors name the file.
#include <cstdint>
#include <string_view>

#include "sim/io/network_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  loopscope::Network g;
  const loopscope::Status s = loopscope::parse_network_json(
      std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json", &g);
  if (s.ok()) {
    if (!loopscope::check_network(g.nodes(), g.arcs()).ok()) __builtin_trap();
  } else if (s.message().find("fuzz.json") == std::string::npos) {
    __builtin_trap();
  }
  return 0;
}

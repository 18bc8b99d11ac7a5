// GraphML network reader on arbitrary bytes: must return a Status, never crash, hang or
// exhaust memory; a network it accepts must pass check_network.
#include <cstdint>
#include <string_view>

#include "sim/io/graphml.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  loopscope::Network g;
  const loopscope::Status s = loopscope::parse_graphml(
      std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.graphml", &g);
  if (s.ok()) {
    if (!loopscope::check_network(g.nodes(), g.arcs()).ok()) __builtin_trap();
  } else if (s.message().find("fuzz.graphml") == std::string::npos) {
    __builtin_trap();  // every error names its file
  }
  return 0;
}

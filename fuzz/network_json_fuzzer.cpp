// JSON network reader on arbitrary bytes: a Status, never a crash; accepted networks
// are valid, errors name the file. What the direct reader (sim/io/network_json_direct.h)
// accepts, the general one accepts too, as the same network.
#include <bit>
#include <cstdint>
#include <string_view>

#include "sim/io/network_json.h"
#include "sim/io/network_json_direct.h"

namespace {

bool same_bits(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

bool same_network(const loopscope::Network& a, const loopscope::Network& b) {
  if (a.name() != b.name() || a.node_count() != b.node_count() || a.arc_count() != b.arc_count()) {
    return false;
  }
  for (int v = 0; v < a.node_count(); ++v) {
    if (a.node(v).id != b.node(v).id || !same_bits(a.node(v).x, b.node(v).x) ||
        !same_bits(a.node(v).y, b.node(v).y)) {
      return false;
    }
  }
  for (int i = 0; i < a.arc_count(); ++i) {
    const loopscope::Arc &x = a.arcs()[i], &y = b.arcs()[i];
    if (x.from != y.from || x.to != y.to || !same_bits(x.travel_s, y.travel_s)) return false;
  }
  return a.extras().arc_via == b.extras().arc_via &&
         a.extras().arc_length_m == b.extras().arc_length_m &&
         a.extras().no_through == b.extras().no_through && a.projection() == b.projection();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  loopscope::Network g;
  const loopscope::Status s = loopscope::parse_network_json(text, "fuzz.json", &g);
  if (s.ok()) {
    if (!loopscope::check_network(g.nodes(), g.arcs()).ok()) __builtin_trap();
  } else if (s.message().find("fuzz.json") == std::string::npos) {
    __builtin_trap();
  }
  loopscope::Network direct, general;
  if (loopscope::read_network_json_direct(text, "fuzz", &direct)) {
    if (!loopscope::parse_network_json_general(text, "fuzz.json", &general).ok()) __builtin_trap();
    if (!same_network(direct, general)) __builtin_trap();
  }
  return 0;
}

#include "sim/config.h"

#include <cassert>

namespace loopscope {

Config config_by_id(int id) {
  assert(id >= 1 && id <= kConfigCount && "configurations are numbered 1..6");
  struct Row {
    const char* name;
    bool obstacles, comm, memory, self_reroute;
  };
  static constexpr Row kRows[kConfigCount] = {
      {"no-obstacles", false, false, false, false}, {"no-reroute", true, false, false, false},
      {"comm-only", true, true, false, false},      {"reroute-no-memory", true, true, false, true},
      {"memory-only", true, true, true, false},     {"reroute-memory", true, true, true, true},
  };
  const Row& row = kRows[id - 1];
  Config c;
  c.id = id;
  c.name = row.name;
  c.obstacles = row.obstacles;
  c.comm = row.comm;
  c.memory = row.memory;
  c.self_reroute = row.self_reroute;
  return c;
}

Config config_like(int id, const Config& model) {
  Config c = model;
  const Config switches = config_by_id(id);
  c.id = switches.id;
  c.name = switches.name;
  c.obstacles = switches.obstacles;
  c.comm = switches.comm;
  c.memory = switches.memory;
  c.self_reroute = switches.self_reroute;
  return c;
}

}  // namespace loopscope

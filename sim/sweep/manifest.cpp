#include "sim/sweep/manifest.h"

#include <bit>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "sim/base/json_text.h"

namespace loopscope {

namespace {
class Fnv1a64 {
 public:
  void add(uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h_ ^= (v >> (8 * i)) & 0xffu;
      h_ *= 0x100000001b3ULL;
    }
  }
  void add(double v) { add(std::bit_cast<uint64_t>(v)); }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_ = 0xcbf29ce484222325ULL;
};
}  // namespace

std::string network_fingerprint(const Network& g) {
  Fnv1a64 h;
  h.add(static_cast<uint64_t>(g.node_count()));
  for (const Node& n : g.nodes()) {
    h.add(n.x);
    h.add(n.y);
  }
  h.add(static_cast<uint64_t>(g.arc_count()));
  for (const Arc& a : g.arcs()) {
    h.add(static_cast<uint64_t>(a.from));
    h.add(static_cast<uint64_t>(a.to));
    h.add(a.travel_s);
  }
  char buf[32];
  std::snprintf(buf, sizeof(buf), "fnv1a64:%016llx", static_cast<unsigned long long>(h.value()));
  return buf;
}

SweepManifest make_sweep_manifest(const Network& network, const SweepGrid& grid, uint64_t seed,
                                  ShardSpec shard) {
  SweepManifest m;
  m.network_name = network.name();
  m.network_nodes = network.node_count();
  m.network_arcs = network.arc_count();
  m.network_fingerprint = network_fingerprint(network);
  m.seed = seed;
  m.grid = grid;
  m.shard = shard;
  return m;
}

std::string sweep_manifest_json(const SweepManifest& m) {
  nlohmann::ordered_json j;
  j["format"] = kSweepFormat;
  j["version"] = kSweepFormatVersion;
  j["loopscope"] = m.loopscope_version;
  j["network"] = {{"name", m.network_name},
                  {"nodes", m.network_nodes},
                  {"arcs", m.network_arcs},
                  {"fingerprint", m.network_fingerprint}};
  j["seed"] = m.seed;
  j["grid"] = grid_to_json(m.grid);
  j["cells"] = m.grid.cell_count();
  j["runs"] = m.grid.run_count();
  const int64_t shard_cells = m.shard.cells_in(m.grid.cell_count());
  j["shard"] = {{"index", m.shard.index},
                {"count", m.shard.count},
                {"cells", shard_cells},
                {"runs", shard_cells * static_cast<int64_t>(m.grid.configs.size())},
                {"assignment", "cell c belongs to shard (c mod count) + 1"}};
  return json_text(j, 2) + "\n";
}

Status parse_sweep_manifest(std::string_view text, const std::string& name, SweepManifest* out) {
  // Ordered: a grid's "vary" keys keep their order (the first varies slowest).
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    return Status::Corrupt(name + ": not valid JSON: " + e.what());
  }
  auto bad = [&](const std::string& field, const std::string& why) {
    return Status::Corrupt(name + ": field '" + field + "': " + why);
  };
  if (!j.is_object() || j.value("format", "") != kSweepFormat) {
    return bad("format", std::string("is not \"") + kSweepFormat + "\": not a sweep manifest");
  }
  if (j.value("version", 0) != kSweepFormatVersion) {
    return bad("version", "must be " + std::to_string(kSweepFormatVersion));
  }
  SweepManifest m;
  try {
    m.loopscope_version = j.at("loopscope").get<std::string>();
    const auto& net = j.at("network");
    m.network_name = net.at("name").get<std::string>();
    m.network_nodes = net.at("nodes").get<int>();
    m.network_arcs = net.at("arcs").get<int>();
    m.network_fingerprint = net.at("fingerprint").get<std::string>();
    if (!json_uint64(j.at("seed"), &m.seed)) return bad("seed", "not an unsigned integer");
    const auto& shard = j.at("shard");
    m.shard.index = shard.at("index").get<int>();
    m.shard.count = shard.at("count").get<int>();
  } catch (const nlohmann::json::exception& e) {
    return Status::Corrupt(name + ": " + e.what());
  }
  if (m.shard.count < 1 || m.shard.index < 1 || m.shard.index > m.shard.count) {
    return bad("shard", "index must be in 1..count");
  }
  if (!j.contains("grid")) return bad("grid", "is missing");
  if (Status s = parse_grid_json(json_text(j["grid"]), name + " (grid)", &m.grid); !s.ok())
    return s;
  *out = std::move(m);
  return Status::Ok();
}

std::string sweep_difference(const SweepManifest& a, const SweepManifest& b) {
  if (a.loopscope_version != b.loopscope_version) {
    return "the loopscope version (" + b.loopscope_version + " vs " + a.loopscope_version + ")";
  }
  if (a.network_fingerprint != b.network_fingerprint || a.network_nodes != b.network_nodes ||
      a.network_arcs != b.network_arcs || a.network_name != b.network_name) {
    return "the network";
  }
  if (a.seed != b.seed) {
    return "the seed (" + std::to_string(b.seed) + " vs " + std::to_string(a.seed) + ")";
  }
  if (!(a.grid == b.grid)) return "the grid";
  if (a.shard.count != b.shard.count) {
    return "the shard count (" + std::to_string(b.shard.count) + " vs " +
           std::to_string(a.shard.count) + ")";
  }
  return "";
}

Status same_sweep(const SweepManifest& a, const std::string& a_name, const SweepManifest& b,
                  const std::string& b_name) {
  if (const std::string what = sweep_difference(a, b); !what.empty()) {
    return Status::InvalidArgument(b_name + ": " + what + " differs from " + a_name +
                                   ": not shards of the same sweep");
  }
  return Status::Ok();
}

}  // namespace loopscope

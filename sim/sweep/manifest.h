#pragma once
// manifest.json of a sweep directory: which sweep (grid, master seed, network, program
// version) and which shard of it the directory holds. `loopscope merge` checks with it that
// its inputs are the shards of one sweep. It records nothing that depends on the machine,
// the thread count or the time, so an unsharded run and a merge write the same bytes.

#include <cstdint>
#include <string>
#include <string_view>

#include "sim/network.h"
#include "sim/base/status.h"
#include "sim/sweep/grid.h"
#include "sim/sweep/shard.h"

namespace loopscope {

inline constexpr const char* kSweepFormat = "loopscope-sweep";
inline constexpr int kSweepFormatVersion = 1;

struct SweepManifest {
  std::string loopscope_version = LOOPSCOPE_VERSION;
  std::string network_name;
  int network_nodes = 0;
  int network_arcs = 0;
  std::string network_fingerprint;  // network_fingerprint()
  uint64_t seed = 1;
  SweepGrid grid;
  ShardSpec shard;
};

// "fnv1a64:<16 hex digits>" over the node coordinates and arcs (bit patterns of the doubles).
std::string network_fingerprint(const Network& network);

SweepManifest make_sweep_manifest(const Network& network, const SweepGrid& grid, uint64_t seed,
                                  ShardSpec shard);
std::string sweep_manifest_json(const SweepManifest& manifest);  // with a final "\n"
Status parse_sweep_manifest(std::string_view text, const std::string& name, SweepManifest* out);

// What differs between the sweeps of `a` and `b` ("the seed (2 vs 1)", `b`'s value first),
// ignoring the shard index; "" when they are shards of one sweep.
std::string sweep_difference(const SweepManifest& a, const SweepManifest& b);

// Ok when `b` is a shard of the same sweep as `a` (everything equal but the shard index);
// otherwise says what differs, naming both files.
Status same_sweep(const SweepManifest& a, const std::string& a_name, const SweepManifest& b,
                  const std::string& b_name);

}  // namespace loopscope

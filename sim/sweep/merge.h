#pragma once
// `loopscope merge`: combines the directories of shards 1..N of one sweep into the directory
// one unsharded run of it writes, byte for byte. It checks that the inputs are shards of the
// same sweep (manifests), that every shard is there once, and that each shard's files hold
// exactly that shard's runs and vehicles, in order; vehicles.csv is streamed, not loaded.

#include <span>
#include <string>

#include "sim/base/status.h"
#include "sim/sweep/paper_data.h"
#include "sim/sweep/tables.h"

namespace loopscope {

// *tables (may be null) receives the merged tables.
Status merge_sweep(std::span<const std::string> shard_dirs, const PaperData& paper,
                   const std::string& out_dir, SweepTables* tables);

}  // namespace loopscope

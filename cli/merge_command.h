#pragma once
// `loopscope merge DIR... --out DIR`: combines the shard directories of one sweep into the
// files one unsharded run writes (docs/sweep.md "Sharding").

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace loopscope {

struct MergeCommandOptions {
  std::vector<std::string> shards;
  std::string out;
  bool quiet = false;
  bool overwrite = false;  // replace an earlier sweep's files in `out`
};

CLI::App* add_merge_command(CLI::App& app, MergeCommandOptions* options);
// 0 on success, 1 when the shards do not form one complete sweep or a file cannot be read or
// written.
int merge_command(const MergeCommandOptions& options);

}  // namespace loopscope

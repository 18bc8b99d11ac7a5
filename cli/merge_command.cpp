#include "cli/merge_command.h"

#include <cstdio>
#include <iostream>

#include "cli/assets.h"
#include "cli/exit_code.h"
#include "sim/sweep/merge.h"
#include "sim/sweep/output.h"

namespace loopscope {

CLI::App* add_merge_command(CLI::App& app, MergeCommandOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "merge", "Combine the shard directories of one sweep into the unsharded sweep's files");
  cmd->add_option("shards", o->shards, "Shard output directories (from sweep --shard K/N)")
      ->required();
  cmd->add_option("--out", o->out, "Output directory")->required();
  cmd->add_flag("--quiet", o->quiet, "Print nothing on success");
  cmd->add_flag("--overwrite", o->overwrite,
                "Replace the files of an earlier sweep in --out (other files there are left "
                "alone); without it such a directory is refused");
  return cmd;
}

int merge_command(const MergeCommandOptions& o) {
  PaperData paper;
  if (Status s = load_paper_data(asset_dir() + "/paper", &paper); !s.ok()) {
    return report_failure("merge", s);
  }
  bool complete = false;  // (only a resume can find its sweep complete)
  if (Status s = prepare_sweep_folder(o.out, SweepManifest{}, false, o.overwrite, &complete);
      !s.ok()) {
    return report_failure("merge", s.suffixed(" (--overwrite replaces them)"));
  }
  SweepTables tables;
  // Every shard problem is a runtime error: the shards are files, not arguments.
  if (Status s = merge_sweep(o.shards, paper, o.out, &tables); !s.ok()) {
    std::cerr << "loopscope merge: " << s.message() << "\n";
    return kExitRuntime;
  }
  if (!o.quiet) {
    std::printf("merged %zu shard%s (%lld runs) into %s/\n\n%s", o.shards.size(),
                o.shards.size() == 1 ? "" : "s", static_cast<long long>(tables.grid.run_count()),
                o.out.c_str(), summary_md(tables).c_str());
  }
  return 0;
}

}  // namespace loopscope

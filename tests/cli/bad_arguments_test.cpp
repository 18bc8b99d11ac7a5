// The bad-argument catalogue: command lines a user may type wrong, each with the exit code
// (2 usage, 1 runtime) and the exact words on stderr it must give, and no output left
// behind (docs/bad-inputs.md counts them).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/cli/cli_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::run_loopscope;

struct BadArguments {
  const char* name;
  const char* args;  // {data}: tests/data, {out}: a scratch path that must stay absent
  int exit_code;
  const char* error;  // a substring of stderr
};

void PrintTo(const BadArguments& c, std::ostream* os) { *os << c.args; }

std::string expand(std::string text, const std::string& out) {
  for (const auto& [key, value] :
       {std::pair<std::string, std::string>{"{data}", LOOPSCOPE_TEST_DATA}, {"{out}", out}}) {
    for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at)) {
      text.replace(at, key.size(), value);
      at += value.size();
    }
  }
  return text;
}

class BadArgumentsTest : public ::testing::TestWithParam<BadArguments> {};

TEST_P(BadArgumentsTest, ExitsWithItsCodeAndMessageAndWritesNothing) {
  const BadArguments& c = GetParam();
  static const testing::ScratchDir scratch("loopscope_bad_args_");
  const fs::path out = scratch.fresh(c.name);
  const auto r = run_loopscope(expand(c.args, out.string()));
  EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
  EXPECT_NE(r.err.find(expand(c.error, out.string())), std::string::npos)
      << "expected: " << c.error << "\nstderr: " << r.err;
  EXPECT_FALSE(fs::exists(out)) << out;
  // Nor {out}.json, {out}.graphml or a temporary beside them.
  for (const auto& entry : fs::directory_iterator(scratch.root())) {
    EXPECT_NE(entry.path().filename().string().rfind(std::string(c.name) + ".", 0), 0u)
        << entry.path();
  }
  EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << r.err;
}

const BadArguments kBadArguments[] = {
    // The command line itself.
    {"no_subcommand", "", 2, "A subcommand is required"},
    {"unknown_subcommand", "frobnicate", 2,
     "loopscope: unknown subcommand 'frobnicate' (one of: run, replay, sweep, merge, study, "
     "report, paper, plot, render, network) (see loopscope --help)"},
    {"unknown_flag", "run --vehicels 5", 2,
     "loopscope run: unknown option '--vehicels'; did you mean '--vehicles'? (see loopscope run "
     "--help)"},
    // Typos at every level name the word, list the valid ones and suggest the nearest.
    {"typo_top", "rn", 2, "loopscope: unknown subcommand 'rn' (one of: run, replay, sweep"},
    {"typo_top_suggests", "rn", 2, "did you mean 'run'?"},
    {"typo_replay", "replay lops x.jsonl", 2,
     "loopscope replay: unknown subcommand 'lops' (one of: info, state, events, loops, verify, "
     "clip, diff); did you mean 'loops'? (see loopscope replay --help)"},
    {"typo_render", "render frame x.jsonl -o {out}", 2,
     "loopscope render: unknown subcommand 'frame' (one of: frames, video, figure, loop, check); "
     "did "
     "you mean 'frames'?"},
    {"typo_plot_prefix", "plot box --runs x -o {out}.png", 2, "did you mean 'boxplot'?"},
    {"typo_network", "network inf", 2, "did you mean 'info'?"},
    {"typo_option_singular", "run --vehicle 5", 2,
     "loopscope run: unknown option '--vehicle'; did you mean '--vehicles'?"},
    {"typo_option_sub", "sweep --trial 3 --out {out}", 2, "did you mean '--trials'?"},
    {"typo_option_leaf", "replay state x.jsonl --att 5", 2,
     "loopscope replay state: unknown option '--att'; did you mean '--at'?"},
    {"typo_nothing_near", "run --zebra 1", 2,
     "loopscope run: unknown option '--zebra' (see loopscope run --help)"},
    // run
    {"run_vehicles_negative", "run --vehicles -3", 2,
     "loopscope run: --vehicles: -3 is out of range (1 to 100000)"},
    {"run_vehicles_over_limit", "run --vehicles 100001", 2,
     "--vehicles: 100001 is out of range (1 to 100000)"},
    {"run_vehicles_not_a_number", "run --vehicles many", 2, "--vehicles: 'many' is not a number"},
    {"run_obstacles_negative", "run --obstacles -1", 2,
     "--obstacles: -1 is out of range (0 to 1000000)"},
    {"run_config_9", "run --config 9", 2, "--config: 9 not in {1,2,3,4,5,6,all}"},
    {"run_pattern_unknown", "run --pattern zigzag", 2,
     "--pattern: zigzag not in {left-right,random,od}"},
    {"run_pattern_od_without_demand", "run --pattern od --trace {out}", 2,
     "network 'paper86' has no demand table for the od pattern (a TNTP set's X_trips.tntp "
     "beside its X_net.tntp)"},
    {"run_seed_abc", "run --seed abc", 2, "--seed: abc is not a seed"},
    {"run_seed_negative", "run --seed -1 --trace {out}", 2,
     "--seed: -1 is not a seed (an integer from 0 to 18446744073709551615)"},
    {"sweep_seed_past_2_64", "sweep --seed 18446744073709551616 --out {out}", 2,
     "--seed: 18446744073709551616 is not a seed"},
    {"network_generate_seed_abc", "network generate --seed abc -o {out}.graphml", 2,
     "--seed: abc is not a seed"},
    {"run_trial_negative", "run --trial -1", 2, "--trial: -1 is out of range (0 to 1000000000)"},
    {"run_missing_network", "run --network /no/such/net.graphml --trace {out}", 1,
     "loopscope run: cannot read /no/such/net.graphml: No such file or directory"},
    {"run_network_too_deep", "run --network {data}/networks/bad/limit_too_deep.json --trace {out}",
     1, "limit_too_deep.json:4: JSON nesting deeper than 64 (limit 64)"},
    {"run_too_many_obstacles", "run --obstacles 86 --trace {out}", 2, "86 obstacles"},
    // sweep
    {"sweep_shard_3_of_2", "sweep --shard 3/2 --out {out}", 2,
     "loopscope sweep: --shard: '3/2' needs 1 <= K <= N"},
    {"sweep_trials_abc", "sweep --trials abc --out {out}", 2, "--trials: 'abc' is not an integer"},
    {"sweep_trials_zero", "sweep --trials 0 --out {out}", 2,
     "impossible grid: trials: must be at least 1 (got 0)"},
    {"sweep_vehicles_not_a_list", "sweep --vehicles 15,x --out {out}", 2,
     "--vehicles: 'x' is not an integer"},
    {"sweep_vehicles_over_limit", "sweep --vehicles 200000 --out {out}", 2,
     "impossible grid: vehicles: 200000 is out of range [1, 100000]"},
    {"sweep_configs_7", "sweep --configs 1,7 --out {out}", 2,
     "impossible grid: configs: 7 is out of range [1, 6]"},
    {"sweep_too_many_runs", "sweep --trials 1000000 --out {out}", 2,
     "impossible grid: the grid has more than 10000000 runs (limit 10000000)"},
    {"sweep_threads_over_limit", "sweep --threads 5000 --out {out}", 2,
     "loopscope sweep: --threads: 5000 is out of range (0 to 4096)"},
    {"sweep_missing_grid", "sweep --grid /no/such/grid.json --out {out}", 1,
     "cannot read /no/such/grid.json: No such file or directory"},
    {"sweep_bad_grid", "sweep --grid {data}/grids/bad/vehicles_twice.json --out {out}", 2,
     "vehicles_twice.json: vehicles: 15 is listed twice"},
    {"sweep_grid_is_a_folder", "sweep --grid {data}/grids --out {out}", 1, "grids: Is a directory"},
    {"plot_width_out_of_range", "plot lines --width 200 -o {out}", 2,
     "loopscope plot lines: --width: 200 is out of range (1 to 100)"},
    // render
    {"render_no_subcommand", "render", 2, "A subcommand is required"},
    {"render_size_0x0", "render frames x.jsonl --size 0x0 -o {out}", 2,
     "--size 0x0: out of range (1 to 16384 pixels a side, at most 67 million pixels)"},
    {"render_size_huge", "render frames x.jsonl --size 100000x100000 -o {out}", 2,
     "--size 100000x100000: out of range"},
    {"render_size_not_wxh", "render frames x.jsonl --size big -o {out}", 2,
     "--size 'big': expected WIDTHxHEIGHT, e.g. 1920x1080"},
    {"render_fps_zero", "render frames x.jsonl --fps 0 -o {out}", 2,
     "--fps must be a positive number"},
    {"render_fps_nan", "render frames x.jsonl --fps nan -o {out}", 2,
     "--fps must be a positive number"},
    {"render_to_not_a_number", "render frames x.jsonl --to soon -o {out}", 2,
     "--to 'soon' is not a number"},
    {"render_missing_trace", "render frames /no/such/trace.jsonl -o {out}", 1,
     "/no/such/trace.jsonl: cannot open"},
    {"render_bad_trace", "render frames {data}/traces/bad/limit_header_too_deep.jsonl -o {out}", 1,
     "limit_header_too_deep.jsonl:1: header: JSON nesting deeper than 64 (limit 64)"},
    {"render_video_odd_width", "render video x.jsonl --size 641x480 -o {out}.mp4", 2,
     "--size 641x480: H.264 in yuv420p needs an even width and height"},
    {"render_video_avi", "render video x.jsonl -o {out}.avi", 2,
     ".avi: cannot write a video as '.avi': name it .mp4 (or .m4v), .mov or .mkv"},
    {"render_loop_avi", "render loop -o {out}.avi", 2, "cannot write a video as '.avi'"},
    {"render_figure_3", "render figure x.jsonl --figure 3 -o {out}.png", 2,
     "--figure: 3 not in {2,4}"},
    // plot, replay, network
    {"plot_missing_runs", "plot boxplot --runs /no/such/sweep/ -o {out}.png", 1, "/no/such/sweep"},
    {"replay_missing_trace", "replay info /no/such/trace.jsonl", 1,
     "/no/such/trace.jsonl: cannot open"},
    {"network_info_missing", "network info /no/such/net.graphml", 1,
     "cannot read /no/such/net.graphml: No such file or directory"},
    // network import: bad files, exact messages, nothing written (docs/bad-inputs.md)
    {"network_import_truncated_pbf",
     "network import {data}/osm/bad/truncated.osm.pbf -o {out}.graphml", 1,
     "loopscope network import: {data}/osm/bad/truncated.osm.pbf: not a complete OSM file (PBF "
     "error: unexpected EOF)\n"},
    {"network_import_not_pbf", "network import {data}/osm/bad/not_pbf.osm.pbf -o {out}.json", 1,
     "{data}/osm/bad/not_pbf.osm.pbf: not a complete OSM file (PBF error: invalid BlobHeader "
     "size (> max_blob_header_size))"},
    {"network_import_tntp_missing_column",
     "network import {data}/networks/tntp/bad/missing_column_net.tntp -o {out}.json", 1,
     "loopscope network import: {data}/networks/tntp/bad/missing_column_net.tntp:5: "
     "free_flow_time: missing (the line has 4 columns)\n"},
    {"network_import_tntp_unknown_node",
     "network import {data}/networks/tntp/bad/unknown_node_net.tntp -o {out}.json", 1,
     "loopscope network import: {data}/networks/tntp/bad/unknown_node_net.tntp:5: term_node: "
     "node '9' is not a node (3 nodes, numbered from 1)\n"},
    {"run_tntp_unknown_node",
     "run --network {data}/networks/tntp/bad/unknown_node_net.tntp --trace {out}", 1,
     "unknown_node_net.tntp:5: term_node: node '9' is not a node"},
    {"network_import_unknown_crs",
     "network import {data}/networks/bad/unknown_crs.graphml -o {out}.json", 1,
     "loopscope network import: {data}/networks/bad/unknown_crs.graphml:8: crs: unknown "
     "coordinate reference system 'epsg:999999' (PROJ does not know it)\n"},
    {"network_import_bad_output", "network import {data}/osm/small.osm.pbf -o {out}.txt", 2,
     "the output must end in .graphml or .json"},
    {"network_import_bad_ways",
     "network import {data}/osm/small.osm.pbf --ways boats -o {out}.json", 2,
     "--ways: boats not in"},
    {"network_generate_bad_grid", "network generate --grid 10by10 -o {out}.json", 2,
     "--grid 10by10: expected WxH, e.g. 320x320"},
    {"network_generate_grid_too_small", "network generate --grid 1x5 -o {out}.json", 2,
     "the grid needs at least 2 x 2 nodes"},
    {"run_tntp_bad_unit", "run --network x_net.tntp --tntp-time-unit fortnight", 2,
     "--tntp-time-unit: fortnight not in"},
};

std::string CaseName(const ::testing::TestParamInfo<BadArguments>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Catalogue, BadArgumentsTest, ::testing::ValuesIn(kBadArguments), CaseName);

}  // namespace
}  // namespace loopscope

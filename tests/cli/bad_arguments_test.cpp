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
  EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << r.err;
}

const BadArguments kBadArguments[] = {
    // The command line itself.
    {"no_subcommand", "", 2, "A subcommand is required"},
    {"unknown_subcommand", "frobnicate", 2,
     "loopscope: unknown subcommand 'frobnicate' (one of: run replay sweep merge paper plot render "
     "network); see loopscope --help"},
    {"unknown_flag", "run --vehicels 5", 2,
     "The following arguments were not expected: 5 --vehicels"},
    // run
    {"run_vehicles_negative", "run --vehicles -3", 2,
     "--vehicles: Value -3 not in range 1 to 100000"},
    {"run_vehicles_over_limit", "run --vehicles 100001", 2,
     "--vehicles: Value 100001 not in range 1 to 100000"},
    {"run_vehicles_not_a_number", "run --vehicles many", 2,
     "--vehicles: Value many not in range 1 to 100000"},
    {"run_obstacles_negative", "run --obstacles -1", 2,
     "--obstacles: Value -1 not in range 0 to 1000000"},
    {"run_config_9", "run --config 9", 2, "--config: 9 not in {1,2,3,4,5,6,all}"},
    {"run_pattern_unknown", "run --pattern zigzag", 2,
     "--pattern: zigzag not in {left-right,random}"},
    {"run_seed_abc", "run --seed abc", 2, "--seed: abc is not a seed"},
    {"run_seed_negative", "run --seed -1 --trace {out}", 2,
     "--seed: -1 is not a seed (an integer from 0 to 18446744073709551615)"},
    {"sweep_seed_past_2_64", "sweep --seed 18446744073709551616 --out {out}", 2,
     "--seed: 18446744073709551616 is not a seed"},
    {"network_generate_seed_abc", "network generate --seed abc -o {out}.graphml", 2,
     "--seed: abc is not a seed"},
    {"run_trial_negative", "run --trial -1", 2, "--trial: Value -1 not in range"},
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
     "--threads: Value 5000 not in range"},
    {"sweep_missing_grid", "sweep --grid /no/such/grid.json --out {out}", 1,
     "cannot read /no/such/grid.json: No such file or directory"},
    {"sweep_bad_grid", "sweep --grid {data}/grids/bad/vehicles_twice.json --out {out}", 2,
     "vehicles_twice.json: vehicles: 15 is listed twice"},
    {"sweep_grid_is_a_folder", "sweep --grid {data}/grids --out {out}", 1, "grids: Is a directory"},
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
    {"render_video_odd_width", "render video x.jsonl --size 641x480 -o {out}", 2,
     "--size 641x480: H.264 in yuv420p needs an even width and height"},
    {"render_figure_3", "render figure x.jsonl --figure 3 -o {out}.png", 2,
     "--figure: 3 not in {2,4}"},
    // plot, replay, network
    {"plot_missing_runs", "plot boxplot --runs /no/such/sweep/ -o {out}.png", 1, "/no/such/sweep"},
    {"replay_missing_trace", "replay info /no/such/trace.jsonl", 1,
     "/no/such/trace.jsonl: cannot open"},
    {"network_info_missing", "network info /no/such/net.graphml", 1,
     "cannot read /no/such/net.graphml: No such file or directory"},
};

std::string CaseName(const ::testing::TestParamInfo<BadArguments>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Catalogue, BadArgumentsTest, ::testing::ValuesIn(kBadArguments), CaseName);

}  // namespace
}  // namespace loopscope

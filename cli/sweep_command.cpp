#include "cli/sweep_command.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "cli/assets.h"
#include "cli/command_line.h"
#include "cli/exit_code.h"
#include "cli/seed_option.h"
#include "sim/base/file_io.h"
#include "sim/base/input_limits.h"
#include "sim/base/thread_count.h"
#include "sim/io/network_files.h"
#include "sim/sweep/checkpoint.h"
#include "sim/sweep/output.h"

namespace loopscope {

CLI::App* add_sweep_command(CLI::App& app, SweepCommandOptions* o) {
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run a factorial grid of scenarios x configurations x trials (the paper's experiment)");
  cmd->add_option("--network", o->network,
                  "Network file (GraphML or JSON); default: shipped paper86");
  cmd->add_option("--grid", o->grid, "Grid JSON file (docs/sweep.md); flags below override it");
  cmd->add_option("--vehicles", o->vehicles, "Vehicle counts, e.g. 15,35,55");
  cmd->add_option("--obstacles", o->obstacles, "Obstacle counts, e.g. 6,20");
  cmd->add_option("--patterns", o->patterns, "Trip patterns: left-right,random");
  cmd->add_option("--configs", o->configs, "Configurations, e.g. 1,2,3,4,5,6 or all");
  cmd->add_option("--trials", o->trials, "Trials per cell (default 3)");
  cmd->add_option("--seed", o->seed, "Master seed (default 1)")->check(seed_validator());
  cmd->add_option("--threads", o->threads, "Worker threads; 0: one per core")
      ->check(number_range(0, 4096));
  cmd->add_option("--shard", o->shard, "Run only the K-th of N disjoint slices: K/N");
  cmd->add_option("--out", o->out, "Output directory (default outputs/sweep)");
  cmd->add_flag("--quiet", o->quiet, "No progress line and no summary on stdout");
  cmd->add_flag("--overwrite", o->overwrite,
                "Replace the files of an earlier sweep in the output directory (other files there "
                "are left alone); without it such a directory is refused");
  cmd->add_flag("--resume", o->resume,
                "Continue an interrupted sweep from <out>/checkpoint, running only its missing "
                "runs (starts afresh when there is none)");
  return cmd;
}

namespace {

// Applies the command line's grid flags over `grid`.
Status apply_flags(const SweepCommandOptions& o, SweepGrid* grid) {
  if (!o.vehicles.empty()) {
    if (Status s = parse_int_list(o.vehicles, "--vehicles", &grid->vehicles); !s.ok()) return s;
  }
  if (!o.obstacles.empty()) {
    if (Status s = parse_int_list(o.obstacles, "--obstacles", &grid->obstacles); !s.ok()) return s;
  }
  if (!o.patterns.empty()) {
    if (Status s = parse_pattern_list(o.patterns, &grid->patterns); !s.ok()) return s;
  }
  if (!o.configs.empty()) {
    if (Status s = parse_config_list(o.configs, &grid->configs); !s.ok()) return s;
  }
  if (!o.trials.empty()) {
    int v = 0;
    const auto [end, ec] = std::from_chars(o.trials.data(), o.trials.data() + o.trials.size(), v);
    if (ec != std::errc() || end != o.trials.data() + o.trials.size()) {
      return Status::InvalidArgument("--trials: '" + o.trials + "' is not an integer");
    }
    grid->trials = v;
  }
  return Status::Ok();
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), s < 10 ? "%.2f s" : "%.0f s", s);
  return buf;
}

// A progress line on stderr ("\r"-rewritten), only when stderr is a terminal.
class ProgressLine {
 public:
  ProgressLine(const std::atomic<int64_t>& done, int64_t total, bool enabled)
      : done_(done), total_(total) {
    if (!enabled || !::isatty(2)) return;
    start_ = std::chrono::steady_clock::now();
    thread_ = std::jthread([this](std::stop_token stop) {
      std::unique_lock lock(mutex_);
      while (!stop.stop_requested()) {
        print();
        wake_.wait_for(lock, stop, std::chrono::milliseconds(200), [] { return false; });
      }
    });
  }
  ~ProgressLine() { finish(); }

  void finish() {
    if (!thread_.joinable()) return;
    thread_.request_stop();
    thread_.join();
    print();
    std::fputc('\n', stderr);
  }

 private:
  void print() const {
    const int64_t done = done_.load(std::memory_order_relaxed);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
    std::string eta = "-";
    if (rate > 0) eta = seconds_text(static_cast<double>(total_ - done) / rate);
    std::fprintf(stderr, "\rsweep: %lld/%lld runs (%.0f%%), %.0f runs/s, ETA %s   ",
                 static_cast<long long>(done), static_cast<long long>(total_),
                 total_ ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 100.0,
                 rate, eta.c_str());
    std::fflush(stderr);
  }

  const std::atomic<int64_t>& done_;
  int64_t total_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable_any wake_;
  std::jthread thread_;
};

// SIGINT and SIGTERM ask the sweep to stop: the workers finish or drop the cell they run, the
// checkpoint is synced, and the command exits 128 + the signal. SA_RESETHAND: a second signal
// kills at once (the checkpoint tolerates the record it may tear).
std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

extern "C" void on_stop_signal(int signal_number) {
  g_signal = signal_number;
  g_stop.store(true);
}

void install_stop_handlers() {
  struct sigaction action = {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART | SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

// The command line that resumes this sweep: the flags that define it, then --resume.
std::string resume_command(const SweepCommandOptions& o) {
  auto quoted = [](const std::string& word) {
    if (!word.empty() &&
        word.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789"
                               "_./,:=+-@%") == std::string::npos) {
      return word;
    }
    std::string q = "'";
    for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  std::string cmd = "loopscope sweep";
  auto add = [&](const char* flag, const std::string& value) {
    if (!value.empty()) cmd += std::string(" ") + flag + " " + quoted(value);
  };
  add("--network", o.network);
  add("--grid", o.grid);
  add("--vehicles", o.vehicles);
  add("--obstacles", o.obstacles);
  add("--patterns", o.patterns);
  add("--configs", o.configs);
  add("--trials", o.trials);
  if (o.seed != 1) add("--seed", std::to_string(o.seed));
  if (o.threads != 0) add("--threads", std::to_string(o.threads));
  add("--shard", o.shard);
  add("--out", o.out);
  if (o.quiet) cmd += " --quiet";
  return cmd + " --resume";
}

// A test hook, not a feature: LOOPSCOPE_TEST_HOLD_AFTER_CELLS=K makes the sweep wait, once K
// cells are in the checkpoint, until it is asked to stop (or 60 s pass), so a test can
// interrupt it at a known point whatever the machine's speed.
std::function<void(int64_t)> test_hold_hook() {
  const char* env = std::getenv("LOOPSCOPE_TEST_HOLD_AFTER_CELLS");
  if (!env || !*env) return {};
  const int64_t hold_at = std::atoll(env);
  return [hold_at](int64_t cells) {
    if (cells != hold_at) return;
    for (int k = 0; k < 12000 && !g_stop.load(); ++k) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  };
}

// The grid the command line asks for: the paper's, or the grid file's, with the flags over it.
Status read_grid(const SweepCommandOptions& o, SweepGrid* grid) {
  if (!o.grid.empty()) {
    std::string text;  // at most 1 MiB, refused before it is read
    if (Status s = read_file(o.grid, limits::kMaxGridFileBytes, "the grid file", &text); !s.ok()) {
      return s;
    }
    if (Status s = parse_grid_json(text, o.grid, grid); !s.ok()) return s;
  }
  if (Status s = apply_flags(o, grid); !s.ok()) return s;
  if (Status s = check_grid(*grid); !s.ok()) return s.prefixed("impossible grid: ");
  return Status::Ok();
}

// Everything a sweep needs before its first run, each checked up front: a grid the network
// cannot hold, an unreadable file or a checkpoint of another sweep is refused before any run.
struct SweepPlan {
  SweepGrid grid;  // the paper's unless the command line says otherwise
  SweepRunOptions run;
  Network network;
  PaperData paper;
  bool complete = false;  // --resume found this sweep complete: nothing to run
};

Status plan_sweep(const SweepCommandOptions& o, SweepPlan* plan) {
  if (Status s = read_grid(o, &plan->grid); !s.ok()) return s;
  plan->run.seed = o.seed;
  plan->run.threads = o.threads;
  if (!o.shard.empty()) {
    if (Status s = parse_shard(o.shard, &plan->run.shard); !s.ok()) return s.prefixed("--shard: ");
  }
  const std::string network_path = o.network.empty() ? default_network_path() : o.network;
  if (Status s = load_network(network_path, &plan->network); !s.ok()) return s;
  // Every cell of the grid is drawn before anything runs, so an impossible grid is refused
  // up front, and the same way by every shard.
  if (Status s = check_sweep_cells(plan->network, plan->grid, o.seed); !s.ok()) {
    return s.prefixed("impossible grid on " + network_path + ": ");
  }
  if (Status s = load_paper_data(asset_dir() + "/paper", &plan->paper); !s.ok()) return s;
  // An earlier sweep's files in --out would mix with this one's; a checkpoint left there is
  // continued only with --resume, and only by the same sweep.
  const SweepManifest manifest =
      make_sweep_manifest(plan->network, plan->grid, o.seed, plan->run.shard);
  if (Status s = prepare_sweep_folder(o.out, manifest, o.resume, o.overwrite, &plan->complete);
      !s.ok()) {
    return s.suffixed(" (--overwrite replaces them" +
                      std::string(o.resume ? ")" : "; --resume continues an interrupted sweep)"));
  }
  return check_checkpoint_use(o.out, manifest, o.resume);
}

void print_resume_report(const SweepCommandOptions& o, const SweepWriteReport& report) {
  const std::string checkpoint = checkpoint_dir(o.out);
  if (!report.resumed) {
    std::printf("resume: no checkpoint in %s, so the whole sweep ran\n", o.out.c_str());
    return;
  }
  std::printf("resumed: %lld of %lld runs were in %s", static_cast<long long>(report.runs_resumed),
              static_cast<long long>(report.runs), checkpoint.c_str());
  if (report.dropped_records > 0) {
    std::printf(" (%lld torn or invalid record%s dropped and recomputed)",
                static_cast<long long>(report.dropped_records),
                report.dropped_records == 1 ? "" : "s");
  }
  std::printf("\n");
}

void print_summary(const SweepCommandOptions& o, const SweepPlan& plan,
                   const SweepWriteReport& report, const SweepTables& tables, double seconds) {
  const SweepGrid& grid = plan.grid;
  const ShardSpec& shard = plan.run.shard;
  const int threads = threads_for_items(o.threads, shard.cells_in(grid.cell_count()));
  std::printf(
      "sweep: %lld runs (%s%lld cells x %zu configurations) on %d thread%s in %s (%.0f runs/s)\n",
      static_cast<long long>(report.runs),
      shard.whole() ? "" : ("shard " + shard.str() + ": ").c_str(),
      static_cast<long long>(shard.cells_in(grid.cell_count())), grid.configs.size(), threads,
      threads == 1 ? "" : "s", seconds_text(seconds).c_str(),
      // The rate of this process's runs (not those a resume found done).
      seconds > 0 ? static_cast<double>(report.runs - report.runs_resumed) / seconds : 0.0);
  if (shard.whole()) {
    std::printf(
        "wrote %s/: runs.csv vehicles.csv summary.csv summary.md table1.csv table1.md "
        "table1.tex paper-comparison.md manifest.json\n\n%s",
        o.out.c_str(), summary_md(tables).c_str());
  } else {
    std::printf(
        "wrote %s/: runs.csv vehicles.csv manifest.json (combine the shards with "
        "loopscope merge)\n",
        o.out.c_str());
  }
}

}  // namespace

int sweep_command(const SweepCommandOptions& o) {
  SweepPlan plan;
  if (Status s = plan_sweep(o, &plan); !s.ok()) return report_failure("sweep", s);
  if (plan.complete) {
    if (!o.quiet)
      std::printf("resume: %s holds this sweep, complete: nothing to run\n", o.out.c_str());
    return 0;
  }
  const int64_t runs = plan.run.shard.cells_in(plan.grid.cell_count()) *
                       static_cast<int64_t>(plan.grid.configs.size());
  std::atomic<int64_t> done{0};
  plan.run.runs_done = &done;
  plan.run.stop = &g_stop;
  SweepWriteOptions write_options;
  write_options.resume = o.resume;
  write_options.on_checkpoint = test_hold_hook();
  SweepWriteReport report;
  SweepTables tables;
  const auto start = std::chrono::steady_clock::now();
  Status s;
  install_stop_handlers();
  {
    ProgressLine progress(done, runs, !o.quiet);
    s = write_sweep(plan.network, plan.grid, plan.run, plan.paper, o.out, &tables, write_options,
                    &report);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string checkpoint = checkpoint_dir(o.out);
  if (!s.ok()) {
    const int code = report_failure("sweep", s);
    if (report.runs_finished > 0) {
      std::cerr << "loopscope sweep: " << report.runs_finished << " of " << report.runs
                << " runs finished are kept in " << checkpoint
                << "; once the cause is fixed, resume with: " << resume_command(o) << "\n";
    }
    return code;
  }
  if (report.interrupted) {
    std::cerr << "loopscope sweep: interrupted: " << report.runs_finished << " of " << report.runs
              << " runs finished (in " << checkpoint << "); resume with: " << resume_command(o)
              << "\n";
    return 128 + (g_signal ? static_cast<int>(g_signal) : SIGINT);
  }
  if (!o.quiet && o.resume) print_resume_report(o, report);
  if (!o.quiet) print_summary(o, plan, report, tables, seconds);
  return 0;
}

}  // namespace loopscope

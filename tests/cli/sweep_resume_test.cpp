// Nothing lost: a sweep killed by SIGTERM or SIGINT keeps its finished runs and `--resume`
// completes it into the bytes of an uninterrupted sweep; a full disk or an unwritable folder
// is reported (exit 1, "cannot write <path>: <why>") and leaves no file or temporary behind.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "sim/base/csv.h"
#include "sim/sweep/records.h"
#include "tests/cli/cli_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::run_command;
using testing::run_loopscope;
using testing::slurp;

const testing::ScratchDir scratch_dir("loopscope_cli_resume_");

fs::path scratch(const std::string& name) { return scratch_dir.fresh(name); }

// 8 cells x 6 configurations = 48 runs.
const std::vector<std::string> kGrid = {"--vehicles", "5,12", "--obstacles", "4", "--trials", "2"};
std::string grid_args() {
  std::string s;
  for (const std::string& a : kGrid) s += " " + a;
  return s;
}

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  if (!fs::exists(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

// Every file under `dir` whose name holds ".tmp".
std::vector<std::string> temporaries_under(const fs::path& dir) {
  std::vector<std::string> found;
  if (!fs::exists(dir)) return found;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp") != std::string::npos) {
      found.push_back(e.path().string());
    }
  }
  return found;
}

size_t line_count(const fs::path& p) {
  const std::string text = slurp(p.string());
  return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
}

void expect_same_files(const fs::path& got, const fs::path& want) {
  EXPECT_EQ(files_in(got), files_in(want));
  for (const std::string& f : files_in(want)) {
    EXPECT_EQ(slurp((got / f).string()), slurp((want / f).string())) << f;
  }
}

const fs::path& uninterrupted() {
  static const fs::path dir = [] {
    const fs::path d = scratch("uninterrupted");
    const auto r = run_loopscope("sweep" + grid_args() + " --quiet --out " + d.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return d;
  }();
  return dir;
}

struct Interrupted {
  int exit_code = -1;
  std::string err;
};

// Starts `loopscope sweep` as a child, waits until `hold_cells` cells are in its checkpoint
// (the test hook holds it there, so the signal lands mid-sweep on any machine), sends
// `signal_number` and waits for it to exit.
Interrupted interrupt_sweep(const fs::path& out, int threads, int hold_cells, int signal_number) {
  const fs::path err_path = out.string() + ".stderr";
  std::vector<std::string> args = {LOOPSCOPE_BIN, "sweep"};
  args.insert(args.end(), kGrid.begin(), kGrid.end());
  for (const std::string& a : {std::string("--threads"), std::to_string(threads),
                               std::string("--quiet"), std::string("--out"), out.string()}) {
    args.push_back(a);
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setenv("LOOPSCOPE_TEST_HOLD_AFTER_CELLS", std::to_string(hold_cells).c_str(), 1);
    const int fd = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  Interrupted result;
  if (pid < 0) return result;
  // Wait for the checkpoint to hold the cells (a bound on a hung child, not a timing check).
  const fs::path runs = out / "checkpoint" / "runs.csv";
  const size_t want = 1 + static_cast<size_t>(hold_cells) * 6;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (line_count(runs) < want && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_GE(line_count(runs), want) << "the sweep never checkpointed " << hold_cells << " cells";
  ::kill(pid, signal_number);
  int status = 0;
  ::waitpid(pid, &status, 0);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.err = slurp(err_path.string());
  fs::remove(err_path);
  return result;
}

// The number of runs the interruption message reports as finished.
int64_t finished_in_message(const std::string& err) {
  const size_t at = err.find("interrupted: ");
  if (at == std::string::npos) return -1;
  return std::stoll(err.substr(at + 13));
}

std::string printed_resume_command(const std::string& err) {
  const std::string marker = "resume with: loopscope ";
  const size_t at = err.find(marker);
  if (at == std::string::npos) return "";
  const size_t end = err.find('\n', at);
  return std::string(LOOPSCOPE_BIN) + " " +
         err.substr(at + marker.size(), end - at - marker.size());
}

void check_interrupted(const Interrupted& r, const fs::path& out, int hold_cells, int exit_code) {
  EXPECT_EQ(r.exit_code, exit_code) << r.err;
  EXPECT_NE(r.err.find(" of 48 runs finished"), std::string::npos) << r.err;
  const int64_t finished = finished_in_message(r.err);
  EXPECT_GE(finished, hold_cells * 6) << r.err;
  EXPECT_LT(finished, 48) << r.err;
  // No final file, no temporary: only the checkpoint, whose runs.csv is readable.
  EXPECT_EQ(files_in(out), std::vector<std::string>{"checkpoint"});
  EXPECT_TRUE(temporaries_under(out).empty());
  std::vector<RunRecord> runs;
  const fs::path cp_runs = out / "checkpoint" / "runs.csv";
  const Status s = parse_runs_csv(slurp(cp_runs.string()), cp_runs.string(), &runs);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(static_cast<int64_t>(runs.size()), finished);
  CsvTable vehicles;
  ASSERT_TRUE(
      parse_csv(slurp((out / "checkpoint" / "vehicles.csv").string()), "v", &vehicles).ok());
  int64_t expected_vehicles = 0;
  for (const RunRecord& run : runs) expected_vehicles += run.vehicles;
  EXPECT_EQ(static_cast<int64_t>(vehicles.rows.size()), expected_vehicles);
}

TEST(SweepResume, SigtermThenResumeGivesTheUninterruptedFiles) {
  const fs::path out = scratch("sigterm");
  const Interrupted r = interrupt_sweep(out, 2, 3, SIGTERM);
  check_interrupted(r, out, 3, 143);
  // The command the message gives is the one that resumes.
  const std::string resume = printed_resume_command(r.err);
  ASSERT_FALSE(resume.empty()) << r.err;
  EXPECT_NE(resume.find("--resume"), std::string::npos) << resume;
  const auto done = run_command(resume);
  ASSERT_EQ(done.exit_code, 0) << done.err;
  expect_same_files(out, uninterrupted());
}

TEST(SweepResume, SigintThenResumeOnAnotherThreadCount) {
  for (int threads : {1, 2}) {
    const fs::path out = scratch("sigint");
    const Interrupted r = interrupt_sweep(out, threads, 2, SIGINT);
    check_interrupted(r, out, 2, 130);
    if (threads == 1) {
      EXPECT_EQ(finished_in_message(r.err), 12) << "one thread: exactly 2 cells";
    }
    const auto done =
        run_loopscope("sweep" + grid_args() + " --threads " + std::to_string(3 - threads) +
                      " --resume --out " + out.string());
    ASSERT_EQ(done.exit_code, 0) << done.err;
    EXPECT_NE(done.out.find("resumed: " + std::to_string(finished_in_message(r.err)) +
                            " of 48 runs were in"),
              std::string::npos)
        << done.out;
    expect_same_files(out, uninterrupted());
  }
}

TEST(SweepResume, TornLastCheckpointRecordIsRecomputed) {
  const fs::path out = scratch("torn");
  const Interrupted r = interrupt_sweep(out, 1, 4, SIGTERM);
  ASSERT_EQ(r.exit_code, 143) << r.err;
  // As if killed in the middle of writing the next cell's rows.
  const fs::path runs = out / "checkpoint" / "runs.csv";
  const std::string text = slurp(runs.string());
  std::ofstream(runs, std::ios::app) << text.substr(text.rfind('\n', text.size() - 2) + 1, 20);
  const fs::path vehicles = out / "checkpoint" / "vehicles.csv";
  std::ofstream(vehicles, std::ios::app) << "48,12,4,random";
  const auto done = run_loopscope("sweep" + grid_args() + " --resume --out " + out.string());
  ASSERT_EQ(done.exit_code, 0) << done.err;
  EXPECT_NE(done.out.find("1 torn or invalid record dropped and recomputed"), std::string::npos)
      << done.out;
  expect_same_files(out, uninterrupted());
}

TEST(SweepResume, RefusesAnotherSweepsCheckpointAndAFreshStartOverIt) {
  const fs::path out = scratch("refuse");
  ASSERT_EQ(interrupt_sweep(out, 1, 1, SIGTERM).exit_code, 143);
  const std::string before = slurp((out / "checkpoint" / "runs.csv").string());
  auto r = run_loopscope("sweep" + grid_args() + " --seed 2 --resume --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot resume: " + (out / "checkpoint" / "manifest.json").string() +
                       ": the seed (1 vs 2) differs"),
            std::string::npos)
      << r.err;
  r = run_loopscope("sweep --vehicles 5 --obstacles 4 --trials 2 --resume --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("the grid differs"), std::string::npos) << r.err;
  r = run_loopscope("sweep" + grid_args() + " --out " + out.string());  // no --resume
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("continue it with --resume"), std::string::npos) << r.err;
  EXPECT_EQ(slurp((out / "checkpoint" / "runs.csv").string()), before);
  EXPECT_EQ(files_in(out), std::vector<std::string>{"checkpoint"});
}

TEST(SweepResume, ResumeWithoutACheckpointStartsFromTheBeginning) {
  const fs::path out = scratch("fresh");
  const auto r = run_loopscope("sweep" + grid_args() + " --resume --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("no checkpoint in"), std::string::npos) << r.out;
  expect_same_files(out, uninterrupted());
}

// Runs `args` with writes beyond `kib` KiB per file failing with EFBIG (instead of SIGXFSZ
// killing the process): a full disk, without root.
testing::CommandResult run_with_file_limit(int kib, const std::string& args) {
  return run_command("bash -c 'trap \"\" XFSZ; ulimit -f " + std::to_string(kib) + "; exec " +
                     LOOPSCOPE_BIN + " " + args + "'");
}

TEST(FullDisk, SweepReportsItKeepsFinishedRunsAndResumes) {
  const fs::path want = scratch("full_want");
  const std::string big = " --vehicles 15,35,55 --obstacles 6 --patterns left-right --trials 2";
  ASSERT_EQ(run_loopscope("sweep" + big + " --quiet --out " + want.string()).exit_code, 0);
  ASSERT_GT(fs::file_size(want / "vehicles.csv"), 64u * 1024) << "the limit must bite";

  const fs::path out = scratch("full");
  const auto r = run_with_file_limit(64, "sweep" + big + " --threads 2 --out " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write " + (out / "checkpoint" / "vehicles.csv").string() +
                       ": File too large"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("resume with: loopscope sweep"), std::string::npos) << r.err;
  EXPECT_EQ(files_in(out), std::vector<std::string>{"checkpoint"});
  EXPECT_TRUE(temporaries_under(out).empty());
  // Room again: the resume finishes the job.
  const auto done = run_loopscope("sweep" + big + " --resume --quiet --out " + out.string());
  ASSERT_EQ(done.exit_code, 0) << done.err;
  expect_same_files(out, want);
}

TEST(FullDisk, SweepFinalFileThatCannotBeWrittenLeavesNoTemporary) {
  const fs::path out = scratch("final_blocked");
  // An interrupted sweep, then a folder where its summary.md must go: on --resume every file
  // is written whole, then they are put in place in order and summary.md cannot be. The
  // manifest, which goes last and marks a complete folder, is not there; the checkpoint is
  // kept for the next --resume.
  ASSERT_EQ(interrupt_sweep(out, 1, 1, SIGTERM).exit_code, 143);
  fs::create_directories(out / "summary.md" / "occupied");
  auto r = run_loopscope("sweep" + grid_args() + " --resume --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot write " + (out / "summary.md").string() + ": Is a directory"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(files_in(out), (std::vector<std::string>{"checkpoint", "runs.csv", "summary.csv",
                                                     "summary.md", "vehicles.csv"}));
  EXPECT_TRUE(temporaries_under(out).empty());
  fs::remove_all(out / "summary.md");
  r = run_loopscope("sweep" + grid_args() + " --resume --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_files(out, uninterrupted());
}

TEST(SweepFolder, AnEarlierSweepIsRefusedUnlessOverwriteAndOtherFilesAreKept) {
  const fs::path out = scratch("earlier");
  ASSERT_EQ(run_loopscope("sweep" + grid_args() + " --quiet --out " + out.string()).exit_code, 0);
  std::ofstream(out / "notes.txt") << "mine";
  const std::string runs_before = slurp((out / "runs.csv").string());
  // Another sweep into the same folder would mix two sweeps' files: refused, nothing touched.
  auto r = run_loopscope("sweep" + grid_args() + " --seed 2 --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(out.string() + " already holds an earlier sweep's files (manifest.json, "
                                      "paper-comparison.md, runs.csv, summary.csv, ...)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("--overwrite replaces them"), std::string::npos) << r.err;
  EXPECT_EQ(slurp((out / "runs.csv").string()), runs_before);
  // --resume of the same sweep, complete already: nothing to run, nothing changes.
  r = run_loopscope("sweep" + grid_args() + " --resume --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("holds this sweep, complete: nothing to run"), std::string::npos) << r.out;
  EXPECT_EQ(slurp((out / "runs.csv").string()), runs_before);
  // --resume of another sweep over a complete one is refused too.
  r = run_loopscope("sweep" + grid_args() + " --seed 2 --resume --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("already holds another sweep's files"), std::string::npos) << r.err;
  // --overwrite replaces the sweep's files and leaves the rest.
  r = run_loopscope("sweep" + grid_args() + " --seed 2 --quiet --overwrite --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp((out / "runs.csv").string()), runs_before);
  EXPECT_EQ(slurp((out / "notes.txt").string()), "mine");
}

TEST(FullDisk, SweepFolderThatCannotBeCreatedIsARuntimeError) {
  // /proc refuses new entries even to root.
  const auto r = run_loopscope("sweep" + grid_args() + " --out /proc/loopscope_no/out");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot create the directory /proc/loopscope_no/out"), std::string::npos)
      << r.err;
}

TEST(FullDisk, ReadOnlySweepFolderIsARuntimeError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into a mode-0500 folder anyway";
  const fs::path ro = scratch("readonly");
  fs::create_directories(ro);
  ::chmod(ro.c_str(), 0500);
  const auto r = run_loopscope("sweep" + grid_args() + " --out " + ro.string());
  ::chmod(ro.c_str(), 0700);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("Permission denied"), std::string::npos) << r.err;
  EXPECT_TRUE(files_in(ro).empty());
}

TEST(FullDisk, RunTraceReportsItAndLeavesNoFile) {
  const fs::path dir = scratch("trace");
  fs::create_directories(dir);
  const fs::path trace = dir / "t.jsonl";
  auto r = run_with_file_limit(16, "run --config 4 --trace " + trace.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write " + trace.string() + ": File too large"), std::string::npos)
      << r.err;
  EXPECT_TRUE(files_in(dir).empty());
  // A gzip trace of 7 MB of lines: whole buffers fail on the compressing thread.
  const fs::path gz = dir / "t.jsonl.gz";
  r = run_with_file_limit(16, "run --config 4 --vehicles 500 --trace " + gz.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write " + gz.string() + ": File too large"), std::string::npos)
      << r.err;
  EXPECT_TRUE(files_in(dir).empty());
  r = run_loopscope("run --config 4 --trace /proc/loopscope_no/t.jsonl");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot write /proc/loopscope_no/t.jsonl: No such file or directory"),
            std::string::npos)
      << r.err;
}

TEST(FullDisk, PlotReportsItForEachFormatAndLeavesNoFile) {
  const fs::path sweep = uninterrupted();
  const fs::path dir = scratch("plot");
  fs::create_directories(dir);
  for (const char* name : {"box.png", "box.svg", "box.pdf"}) {
    const fs::path fig = dir / name;
    const auto r = run_with_file_limit(2, "plot boxplot --runs " + sweep.string() +
                                              " --vehicles 12 --obstacles 4 -o " + fig.string());
    EXPECT_EQ(r.exit_code, 1) << name << ": " << r.err;
    EXPECT_NE(r.err.find("cannot write " + fig.string()), std::string::npos) << r.err;
    EXPECT_TRUE(files_in(dir).empty()) << name;
  }
  const auto r = run_loopscope("plot boxplot --runs " + sweep.string() +
                               " --vehicles 12 --obstacles 4 -o /proc/loopscope_no/box.png");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot write /proc/loopscope_no/box.png"), std::string::npos) << r.err;
}

TEST(FullDisk, RenderFramesReportsItAndLeavesNoTemporary) {
  const std::string trace = std::string(LOOPSCOPE_TEST_DATA) + "/traces/render_loop.jsonl";
  const fs::path out = scratch("frames");
  const auto r = run_with_file_limit(
      4, "render frames " + trace + " --from 10 --to 11 --fps 4 --size 640x360 -o " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write " + out.string() + "/frame_"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  EXPECT_TRUE(temporaries_under(out).empty()) << temporaries_under(out).front();
}

}  // namespace
}  // namespace loopscope

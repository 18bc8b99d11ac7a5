#pragma once
// Runs the built loopscope binary as a user would and captures what it says.

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace loopscope::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

inline std::string slurp(const std::string& path) {
  std::string text;
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    std::array<char, 4096> buf;
    size_t n;
    while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) text.append(buf.data(), n);
    std::fclose(f);
  }
  return text;
}

// Runs a shell command line; stdout and stderr are captured apart.
inline CommandResult run_command(const std::string& command) {
  static int counter = 0;
  const std::string err_path = "/tmp/loopscope_cli_test_" + std::to_string(::getpid()) + "_" +
                               std::to_string(counter++) + ".err";
  const std::string cmd = command + " 2>" + err_path;
  CommandResult r;
  std::FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = slurp(err_path);
  std::remove(err_path.c_str());
  return r;
}

// `args` is appended to the binary's path as shell words.
inline CommandResult run_loopscope(const std::string& args) {
  return run_command(std::string(LOOPSCOPE_BIN) + " " + args);
}

// A per-process scratch folder under /tmp, removed when the test program exits.
// fresh(name) empties and returns <root>/name (its parent created, the path itself not).
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& prefix)
      : root_(std::filesystem::temp_directory_path() / (prefix + std::to_string(::getpid()))) {}
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(root_, ec);
  }
  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path fresh(const std::string& name) const {
    const std::filesystem::path dir = root_ / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir.parent_path());
    return dir;
  }

 private:
  std::filesystem::path root_;
};

}  // namespace loopscope::testing

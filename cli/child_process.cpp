#include "cli/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>

#include "sim/base/file_io.h"

extern char** environ;

namespace loopscope {
namespace {

constexpr size_t kKeptErrBytes = 64 * 1024;

// The child that runs, for the SIGTERM handler to pass the signal on to; and whether one came.
std::atomic<pid_t> g_child{0};
volatile std::sig_atomic_t g_terminated = 0;
static_assert(std::atomic<pid_t>::is_always_lock_free, "read in a signal handler");

extern "C" void pass_on_sigterm(int) {
  g_terminated = 1;
  const pid_t child = g_child.load();
  if (child > 0) ::kill(child, SIGTERM);
}

// While a child runs: SIGINT ignored, SIGTERM passed on; the dispositions before come back after.
class ChildSignals {
 public:
  ChildSignals() {
    struct sigaction ignore = {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    sigaction(SIGINT, &ignore, &old_int_);
    struct sigaction pass = {};
    pass.sa_handler = pass_on_sigterm;
    sigemptyset(&pass.sa_mask);
    pass.sa_flags = SA_RESTART;
    sigaction(SIGTERM, &pass, &old_term_);
  }
  ~ChildSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  ChildSignals(const ChildSignals&) = delete;
  ChildSignals& operator=(const ChildSignals&) = delete;

 private:
  struct sigaction old_int_ = {};
  struct sigaction old_term_ = {};
};

// Starts `program` with stdout on `out_fd` and stderr on `err_fd`, SIGINT and SIGTERM at
// their defaults in the child (an ignored signal would stay ignored across exec).
int spawn(const std::string& program, const std::vector<std::string>& args, int out_fd, int err_fd,
          pid_t* pid) {
  std::vector<char*> argv;
  std::string name = "loopscope";
  argv.push_back(name.data());
  std::vector<std::string> words = args;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_fd, 1);
  posix_spawn_file_actions_adddup2(&actions, err_fd, 2);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
  const int error = posix_spawn(pid, program.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  return error;
}

// Reads `fd` to its end (the child's stderr: it ends when the child does), keeping the last
// kKeptErrBytes, and ticks at least every 200 ms.
std::string drain(int fd, const std::function<void()>& tick) {
  std::string text;
  char buffer[4096];
  for (;;) {
    pollfd p = {fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, 200);
    if (tick) tick();
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buffer, static_cast<size_t>(n));
    if (text.size() > 2 * kKeptErrBytes) text.erase(0, text.size() - kKeptErrBytes);
  }
  if (text.size() > kKeptErrBytes) text.erase(0, text.size() - kKeptErrBytes);
  return text;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return 128 + SIGKILL;  // cannot happen for our own child
  }
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace

Status run_child(const std::string& program, const ChildCommand& command,
                 const std::function<void()>& tick, ChildOutcome* outcome) {
  const bool keep = !command.stdout_path.empty();
  const std::string temporary = keep ? temporary_path_for(command.stdout_path) : "/dev/null";
  const int out_fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (out_fd < 0) return write_error(keep ? command.stdout_path : temporary, errno);
  int err_pipe[2];
  if (::pipe2(err_pipe, O_CLOEXEC) != 0) {
    const int error = errno;
    ::close(out_fd);
    if (keep) discard_temporary(temporary);
    return Status::IoError(std::string("cannot make a pipe: ") + std::strerror(error));
  }
  ChildSignals signals;
  pid_t pid = 0;
  const int error = spawn(program, command.args, out_fd, err_pipe[1], &pid);
  ::close(out_fd);
  ::close(err_pipe[1]);
  if (error != 0) {
    ::close(err_pipe[0]);
    if (keep) discard_temporary(temporary);
    return Status::IoError("cannot run " + program + ": " + std::strerror(error));
  }
  g_child.store(pid);
  if (g_terminated) ::kill(pid, SIGTERM);  // came before the handler knew the child
  outcome->err = drain(err_pipe[0], tick);
  ::close(err_pipe[0]);
  outcome->exit_status = wait_for(pid);
  g_child.store(0);
  if (g_terminated && outcome->exit_status == 0) outcome->exit_status = 128 + SIGTERM;
  if (!keep) return Status::Ok();
  if (outcome->exit_status != 0) {
    discard_temporary(temporary);
    return Status::Ok();
  }
  return commit_temporary(temporary, command.stdout_path);
}

std::string command_text(const ChildCommand& command) {
  std::string text = "loopscope";
  for (const std::string& word : command.args) {
    const bool plain =
        !word.empty() && word.find_first_of(" \t\n'\"\\$`*?[]{}();&|<>~#") == std::string::npos;
    if (plain) {
      text += " " + word;
      continue;
    }
    text += " '";
    for (char c : word) text += c == '\'' ? std::string("'\\''") : std::string(1, c);
    text += "'";
  }
  return text;
}

}  // namespace loopscope

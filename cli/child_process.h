#pragma once
// One command line of this binary run again as a child process: how `loopscope paper`
// runs its steps (cli/paper_command.h), each exactly as a user would type it. The child's
// stdout becomes a file, whole or not at all (sim/base/file_io.h), or is dropped; its
// stderr is kept, for the message when it fails.

#include <functional>
#include <string>
#include <vector>

#include "sim/base/status.h"

namespace loopscope {

struct ChildCommand {
  std::vector<std::string> args;  // the words after the program's name: {"run", "--seed", "1"}
  std::string stdout_path;        // the file its stdout becomes; "" drops it
};

struct ChildOutcome {
  int exit_status = 0;  // what it exited with; 128 + N when signal N ended it
  std::string err;      // what it wrote on stderr (its last 64 KiB)
};

// Runs `program` with `command.args` and waits for it, calling `tick` about five times a
// second meanwhile. As system(3) does, this process ignores SIGINT while the child runs (a
// terminal's Ctrl-C reaches the child, which ends, and its status says so); a SIGTERM is
// passed on to the child. An error is what kept the child from running or its stdout from
// its file; how the child itself ended is in *outcome.
Status run_child(const std::string& program, const ChildCommand& command,
                 const std::function<void()>& tick, ChildOutcome* outcome);

// "loopscope run --seed 1" for messages: the binary's name and the arguments.
std::string command_text(const ChildCommand& command);

}  // namespace loopscope

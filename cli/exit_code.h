#pragma once
// How a command ends when it fails, in one place for every subcommand: the message on
// stderr, "loopscope <command>: <what>", and the exit status from the Status's kind. A bad
// argument (a flag's value, a grid, a scenario the network cannot hold) is a usage error,
// exit 2; anything else (a file that cannot be read or does not parse, a full disk, a limit)
// is a runtime error, exit 1.

#include <string>

#include "sim/base/status.h"

namespace loopscope {

inline constexpr int kExitUsage = 2;
inline constexpr int kExitRuntime = 1;

// 0 for ok, kExitUsage for kInvalidArgument, kExitRuntime for every other kind.
int exit_code(const Status& status);

// Prints "loopscope <command>: <message>" to stderr; returns exit_code(status).
// REQUIRES: !status.ok().
int report_failure(const std::string& command, const Status& status);

}  // namespace loopscope

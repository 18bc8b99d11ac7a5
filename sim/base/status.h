#pragma once
// A recoverable error as a small value (leveldb's Status): ok, or a kind and a message that
// names the file, line and field that is wrong. Broken invariants are asserts instead.
//
// The kind says what went wrong, not where: a command maps it to its exit status in one
// place (cli/exit_code.h: a bad argument is a usage error, exit 2; the rest exit 1).
// Libraries name fields and files in their messages, never command-line flags.

#include <string>
#include <utility>

namespace loopscope {

enum class StatusKind {
  kOk,
  kInvalidArgument,  // a value the caller chose is not allowed (out of range, contradictory)
  kNotFound,         // a file, vehicle, node or loop that is asked for does not exist
  kIo,               // the system refused a read or a write (permissions, full disk)
  kCorrupt,          // an input does not parse or breaks its format's rules
  kLimit,            // an input is larger than a limit (sim/base/input_limits.h)
};

// "invalid argument", "not found", "I/O error", "corrupt input", "over a limit"; "ok".
const char* status_kind_name(StatusKind kind);

class Status {
 public:
  Status() = default;  // ok
  static Status Ok() { return Status(); }
  static Status InvalidArgument(std::string message) {
    return Status(StatusKind::kInvalidArgument, std::move(message));
  }
  static Status NotFound(std::string message) {
    return Status(StatusKind::kNotFound, std::move(message));
  }
  static Status IoError(std::string message) { return Status(StatusKind::kIo, std::move(message)); }
  static Status Corrupt(std::string message) {
    return Status(StatusKind::kCorrupt, std::move(message));
  }
  static Status LimitExceeded(std::string message) {
    return Status(StatusKind::kLimit, std::move(message));
  }

  bool ok() const { return kind_ == StatusKind::kOk; }
  StatusKind kind() const { return kind_; }
  const std::string& message() const { return message_; }

  // The same kind with `prefix` before the message ("grid.json: " + ...).
  Status prefixed(const std::string& prefix) const {
    return ok() ? *this : Status(kind_, prefix + message_);
  }
  // The same kind with `suffix` after the message.
  Status suffixed(const std::string& suffix) const {
    return ok() ? *this : Status(kind_, message_ + suffix);
  }

 private:
  Status(StatusKind kind, std::string message) : kind_(kind), message_(std::move(message)) {}
  StatusKind kind_ = StatusKind::kOk;
  std::string message_;
};

}  // namespace loopscope

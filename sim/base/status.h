#pragma once
// A recoverable error as a small value (leveldb's Status): ok, or a message that
// names the file, line and field that is wrong. Broken invariants are asserts instead.

#include <string>
#include <utility>

namespace loopscope {

class Status {
 public:
  Status() = default;  // ok
  static Status Ok() { return Status(); }
  static Status Error(std::string message) { return Status(std::move(message)); }

  bool ok() const { return !failed_; }
  const std::string& message() const { return message_; }

 private:
  explicit Status(std::string message) : failed_(true), message_(std::move(message)) {}
  bool failed_ = false;
  std::string message_;
};

}  // namespace loopscope

#pragma once
// "frames 120/900  85 frames/s" rewritten in place on stderr, only when stderr is a
// terminal (a log or a pipe gets nothing): the render commands' progress.

#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace loopscope {

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled && ::isatty(2)) {}
  void update(int done, int total) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double s = std::chrono::duration<double>(now - start_).count();
    std::fprintf(stderr, "\rframes %d/%d  %.0f frames/s ", done, total, s > 0 ? done / s : 0.0);
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace loopscope

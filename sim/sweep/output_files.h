#pragma once
// A set of output files that appear together: each is written under "<path>.tmp" and
// renamed over its final name only by commit(), after every file has been written in full.
// A set destroyed without commit() removes its temporary files, so a failed or interrupted
// sweep leaves no half-written file under a final name. Every write, flush, fsync and close
// is checked: a full disk reads "cannot write <path>: No space left on device".

#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim/base/status.h"

namespace loopscope {

// One file written piece by piece (runs.csv and vehicles.csv grow as runs finish).
class OutputStream {
 public:
  ~OutputStream();
  OutputStream(const OutputStream&) = delete;
  OutputStream& operator=(const OutputStream&) = delete;

  void write(std::string_view text);
  const std::string& path() const { return path_; }

 private:
  friend class OutputFileSet;
  OutputStream(std::string path, std::FILE* file) : path_(std::move(path)), file_(file) {}
  Status close();

  std::string path_;  // the final path; the data goes to path_ + ".tmp"
  std::FILE* file_ = nullptr;
  std::string buffer_;
  int error_ = 0;  // errno of the first failed write, 0 if none
};

class OutputFileSet {
 public:
  // Creates `dir` (and its parents) if needed.
  explicit OutputFileSet(std::string dir);
  ~OutputFileSet();
  OutputFileSet(const OutputFileSet&) = delete;
  OutputFileSet& operator=(const OutputFileSet&) = delete;

  // Opens "<dir>/<name>.tmp" for streaming; the set owns the stream.
  Status open_stream(const std::string& name, OutputStream** out);
  // Writes a whole file's content to "<dir>/<name>.tmp".
  Status add(const std::string& name, std::string_view content);
  // Closes the streams and renames every temporary file over its final name, in the order
  // they were added. After an error the remaining temporary files are removed.
  Status commit();

  const std::string& dir() const { return dir_; }

 private:
  std::string path_of(const std::string& name) const;

  std::string dir_;
  Status dir_status_;
  std::vector<std::string> files_;  // final paths, in order
  std::vector<std::unique_ptr<OutputStream>> streams_;
  bool committed_ = false;
};

}  // namespace loopscope

#pragma once
// A set of output files that appear together: each is written under its temporary name
// (sim/base/file_io.h) and put in place only by commit(), after every file has been written
// in full and is on disk, in the order they were added (a sweep adds its manifest last, so a
// folder whose manifest is in place is complete). A set destroyed without commit() removes
// its temporary files, so a failed or interrupted sweep leaves no half-written file under a
// final name. Every write, fsync and close is checked: a full disk reads
// "cannot write <path>: No space left on device".

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim/base/file_io.h"
#include "sim/base/status.h"

namespace loopscope {

// One file written piece by piece (runs.csv and vehicles.csv grow as runs finish).
class OutputStream {
 public:
  OutputStream(const OutputStream&) = delete;
  OutputStream& operator=(const OutputStream&) = delete;

  void write(std::string_view text) { file_.write(text); }
  const std::string& path() const { return file_.path(); }

 private:
  friend class OutputFileSet;
  explicit OutputStream(std::string path) : file_(std::move(path)) {}

  AtomicFile file_;
};

class OutputFileSet {
 public:
  // Creates `dir` (and its parents) if needed.
  explicit OutputFileSet(std::string dir);
  ~OutputFileSet();
  OutputFileSet(const OutputFileSet&) = delete;
  OutputFileSet& operator=(const OutputFileSet&) = delete;

  // Opens "<dir>/<name>" (under its temporary name) for streaming; the set owns the stream.
  Status open_stream(const std::string& name, OutputStream** out);
  // A whole file's content for "<dir>/<name>".
  Status add(const std::string& name, std::string_view content);
  // Puts every file in place, in the order they were added. After an error the files not
  // yet in place are removed.
  Status commit();

  const std::string& dir() const { return dir_; }

 private:
  std::string path_of(const std::string& name) const;

  std::string dir_;
  Status dir_status_;
  std::vector<std::unique_ptr<OutputStream>> streams_;  // in the order added
};

}  // namespace loopscope

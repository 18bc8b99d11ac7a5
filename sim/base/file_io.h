#pragma once
// The one way loopscope touches a file (docs/architecture.md, "Files").
//
// Writing: a file appears at its path whole or not at all. It is written under a temporary
// name beside it ("<path>.tmp.<pid>": the same file system, so the rename is atomic, and
// distinct per process), flushed and fsync'd, renamed over the final name, and the folder is
// fsync'd so the rename itself survives a crash. A writer that fails or is destroyed
// unfinished removes its temporary file, and any earlier file at the path stays untouched.
//
// Reading: a whole file at once, refused before it is read when it is larger than a limit.
//
// One wording for each failure, naming the path and what the system said:
//   "cannot read <path>: <strerror>"     "cannot write <path>: <strerror>"
//   "cannot create the directory <path>: <why>"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim/base/status.h"

namespace loopscope {

Status read_error(const std::string& path, int error_number);
Status write_error(const std::string& path, int error_number);

// Creates `dir` and its parents when missing.
Status create_directories(const std::string& dir);

// The names of the entries of `dir` for which `ours(name)` holds, sorted; none when `dir`
// does not exist. Commands that write a folder use it to find an earlier run's files, which
// would mix with theirs.
std::vector<std::string> entries_matching(const std::string& dir,
                                          const std::function<bool(std::string_view)>& ours);
// Removes those entries of `dir` (a folder among them with all it holds).
Status remove_entries(const std::string& dir, const std::vector<std::string>& names);

// Reads the whole file at `path`, of at most `max_bytes`; a larger one is refused before it
// is read: "<path>: <what> is 300 MiB, larger than the limit (limit 256 MiB)" (kLimit).
Status read_file(const std::string& path, int64_t max_bytes, const char* what, std::string* out);

// "<path>.tmp.<pid>".
std::string temporary_path_for(const std::string& path);

// For writers that produce a file by name (libpng, Cairo, libav): once the temporary file is
// complete and closed, fsyncs it, renames it over `path` and fsyncs the folder. On failure
// the temporary file is removed.
Status commit_temporary(const std::string& temporary, const std::string& path);
// Removes `temporary` (after a failed write); no error when it is not there.
void discard_temporary(const std::string& temporary);

// How AtomicFile stores the bytes: as given, or as one gzip member (zlib, default level),
// which `zcat` and `gzip -d` read back.
enum class FileCompression { kNone, kGzip };
// kGzip for a path ending in ".gz", else kNone.
FileCompression compression_for_path(const std::string& path);

// A file written piece by piece: the bytes are buffered and go to the temporary file
// (compressed first in kGzip mode, on a thread of the file's own while the next buffer
// fills); the first failed write is kept and reported by commit(). Not thread-safe: one
// caller thread.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path, FileCompression compression = FileCompression::kNone);
  ~AtomicFile();  // unless committed, closes and removes the temporary file
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Creates the temporary file. Call once, before write().
  Status open();
  void write(std::string_view bytes);
  // Writes what is buffered, fsyncs and closes: the file is whole under its temporary name.
  // Sets of files that appear together finish every file before committing any.
  Status finish();
  // finish() if not done, then puts the file in place (see commit_temporary).
  Status commit();
  // Closes and removes the temporary file; the path is left as it was.
  void discard();

  bool is_open() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }
  // Whole bytes handed to write() so far (before compression).
  int64_t bytes_written() const { return bytes_; }

 private:
  struct Gzip;
  void drain(bool last = false);

  std::string path_;
  std::string temporary_;
  int fd_ = -1;
  bool finished_ = false;  // closed whole, waiting under the temporary name
  std::string buffer_;
  int error_ = 0;  // errno of the first failed write, 0 if none
  int64_t bytes_ = 0;
  std::unique_ptr<Gzip> gzip_;  // kGzip mode's deflate stream
};

// Writes `bytes` as the whole file at `path`, atomically.
Status write_file(const std::string& path, std::string_view bytes);

}  // namespace loopscope

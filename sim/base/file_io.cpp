#include "sim/base/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <system_error>
#include <thread>
#include <utility>

#include <zlib.h>

#include "sim/base/input_limits.h"

namespace loopscope {

namespace {

constexpr size_t kFlushBytes = size_t{1} << 20;

int last_error() { return errno != 0 ? errno : EIO; }

// Writes all of `bytes` to `fd`, retrying short writes; 0 or the errno.
int write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return last_error();
    }
    bytes.remove_prefix(static_cast<size_t>(n));
  }
  return 0;
}

// The folder holding `path`, so a rename into it can be made durable.
std::string folder_of(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

// A rename is durable once the folder's entry is on disk. Best effort: some file systems
// refuse fsync on a directory, and the file's own bytes are already safe.
void sync_folder(const std::string& path) {
  const int fd = ::open(folder_of(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// fsync, rename, fsync the folder; removes `temporary` on failure.
Status put_in_place(const std::string& temporary, const std::string& path) {
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int err = last_error();
    std::remove(temporary.c_str());
    return write_error(path, err);
  }
  sync_folder(path);
  return Status::Ok();
}

}  // namespace

Status read_error(const std::string& path, int error_number) {
  return Status::IoError("cannot read " + path + ": " + std::strerror(error_number));
}

Status write_error(const std::string& path, int error_number) {
  return Status::IoError("cannot write " + path + ": " + std::strerror(error_number));
}

Status create_directories(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir.empty() ? "." : dir, ec);
  if (ec) return Status::IoError("cannot create the directory " + dir + ": " + ec.message());
  return Status::Ok();
}

std::vector<std::string> entries_matching(const std::string& dir,
                                          const std::function<bool(std::string_view)>& ours) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (ours(name)) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

Status remove_entries(const std::string& dir, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    const std::string path = (std::filesystem::path(dir) / name).string();
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
    if (ec) return Status::IoError("cannot remove " + path + ": " + ec.message());
  }
  return Status::Ok();
}

Status read_file(const std::string& path, int64_t max_bytes, const char* what, std::string* out) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return read_error(path, last_error());
  // A regular file's size is known up front; a pipe or device is counted as it is read.
  struct stat st {};
  if (::fstat(fd, &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      ::close(fd);
      return read_error(path, EISDIR);
    }
    if (S_ISREG(st.st_mode) && st.st_size > max_bytes) {
      ::close(fd);
      return Status::LimitExceeded(path + ": " + what + " is " + std::to_string(st.st_size) +
                                   " bytes, larger than the limit (limit " +
                                   limits::byte_text(max_bytes) + ")");
    }
  }
  std::string text;
  if (S_ISREG(st.st_mode)) text.reserve(static_cast<size_t>(st.st_size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t got = ::read(fd, buf, sizeof(buf));
    if (got == 0) break;
    if (got < 0) {
      if (errno == EINTR) continue;
      const int err = last_error();
      ::close(fd);
      return read_error(path, err);
    }
    if (static_cast<int64_t>(text.size()) + got > max_bytes) {
      ::close(fd);
      return Status::LimitExceeded(path + ": " + what + " is larger than the limit (limit " +
                                   limits::byte_text(max_bytes) + ")");
    }
    text.append(buf, static_cast<size_t>(got));
  }
  ::close(fd);
  *out = std::move(text);
  return Status::Ok();
}

std::string temporary_path_for(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

Status commit_temporary(const std::string& temporary, const std::string& path) {
  // On disk before the rename, so a crash cannot leave an empty file under the final name.
  const int fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int err = last_error();
    if (fd >= 0) ::close(fd);
    std::remove(temporary.c_str());
    return write_error(path, err);
  }
  ::close(fd);
  return put_in_place(temporary, path);
}

void discard_temporary(const std::string& temporary) { std::remove(temporary.c_str()); }

FileCompression compression_for_path(const std::string& path) {
  return path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0 ? FileCompression::kGzip
                                                                         : FileCompression::kNone;
}

// kGzip mode: one deflate stream. Each full buffer is compressed and written on a thread of
// its own while the caller fills the next one (compressing a city trace takes as long as
// running the simulation), and the last one on the caller's thread. The stream sees the same
// buffers in the same order either way, so the bytes do not depend on the thread.
struct AtomicFile::Gzip {
  z_stream stream{};
  bool ready = false;
  std::string out;  // compressed bytes not yet written

  // The thread's hand-off: one buffer waiting at most, so the file holds about two buffers'
  // worth of memory.
  std::thread worker;
  std::mutex mutex;
  std::condition_variable changed;
  std::string waiting;
  bool has_waiting = false;
  bool busy = false;  // the worker is compressing a buffer it took
  bool stopping = false;
  int fd = -1;    // the temporary file (AtomicFile::open)
  int error = 0;  // the worker's first failure, read once it is idle

  Gzip() {
    // 15 + 16: a gzip header and trailer around the deflate data.
    ready = deflateInit2(&stream, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8,
                         Z_DEFAULT_STRATEGY) == Z_OK;
  }
  ~Gzip() {
    stop();
    if (ready) deflateEnd(&stream);
  }

  // Compresses `in` (all of it) into `out`; with `last`, ends the member. False on a zlib error.
  bool deflate_all(std::string_view in, bool last) {
    if (!ready) return false;
    stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
    stream.avail_in = static_cast<uInt>(in.size());
    const int flush = last ? Z_FINISH : Z_NO_FLUSH;
    int rc = Z_OK;
    do {
      char chunk[1 << 16];
      stream.next_out = reinterpret_cast<Bytef*>(chunk);
      stream.avail_out = sizeof chunk;
      rc = deflate(&stream, flush);
      if (rc == Z_STREAM_ERROR) return false;
      out.append(chunk, sizeof chunk - stream.avail_out);
    } while (stream.avail_out == 0 || (last && rc != Z_STREAM_END));
    return true;
  }
  // Compresses `in` and writes what comes out to fd: 0 or the errno.
  int compress_and_write(std::string_view in, bool last) {
    if (!deflate_all(in, last)) return EIO;
    const int err = write_all(fd, out);
    out.clear();
    return err;
  }

  // Hands a full buffer to the worker (started on the first), waiting while it still has one
  // queued. `*buffer` is left empty.
  void hand_off(std::string* buffer) {
    std::unique_lock lock(mutex);
    if (!worker.joinable()) worker = std::thread([this] { run(); });
    changed.wait(lock, [&] { return !has_waiting; });
    waiting.swap(*buffer);
    buffer->clear();
    has_waiting = true;
    changed.notify_all();
  }
  // Waits until the worker has written all it was given; its first error, or 0.
  int idle() {
    std::unique_lock lock(mutex);
    changed.wait(lock, [&] { return !has_waiting && !busy; });
    return error;
  }
  void stop() {
    {
      std::lock_guard lock(mutex);
      stopping = true;
    }
    changed.notify_all();
    if (worker.joinable()) worker.join();
  }
  void run() {
    std::string taken;
    std::unique_lock lock(mutex);
    for (;;) {
      changed.wait(lock, [&] { return has_waiting || stopping; });
      if (stopping) return;  // finished (nothing waits) or discarded (the file is dropped)
      taken.swap(waiting);
      has_waiting = false;
      busy = true;
      changed.notify_all();
      const bool skip = error != 0;  // after a failure the file is lost anyway
      lock.unlock();
      const int err = skip ? 0 : compress_and_write(taken, /*last=*/false);
      taken.clear();
      lock.lock();
      if (err != 0 && error == 0) error = err;
      busy = false;
      changed.notify_all();
    }
  }
};

AtomicFile::AtomicFile(std::string path, FileCompression compression)
    : path_(std::move(path)), temporary_(temporary_path_for(path_)) {
  if (compression == FileCompression::kGzip) gzip_ = std::make_unique<Gzip>();
}

AtomicFile::~AtomicFile() { discard(); }

Status AtomicFile::open() {
  fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) return write_error(path_, last_error());
  if (gzip_) gzip_->fd = fd_;
  return Status::Ok();
}

void AtomicFile::write(std::string_view bytes) {
  buffer_.append(bytes);
  bytes_ += static_cast<int64_t>(bytes.size());
  if (buffer_.size() >= kFlushBytes) drain();
}

void AtomicFile::drain(bool last) {
  if (gzip_ && fd_ >= 0 && error_ == 0) {
    // buffer_ holds at most about kFlushBytes, well under zlib's 4 GiB avail_in.
    if (!last) {
      gzip_->hand_off(&buffer_);
      return;
    }
    error_ = gzip_->idle();
    if (error_ == 0) error_ = gzip_->compress_and_write(buffer_, /*last=*/true);
    buffer_.clear();
    return;
  }
  if (fd_ >= 0 && error_ == 0 && !buffer_.empty()) error_ = write_all(fd_, buffer_);
  buffer_.clear();
}

Status AtomicFile::finish() {
  if (finished_) return Status::Ok();
  if (fd_ < 0) return write_error(path_, error_ != 0 ? error_ : EBADF);
  drain(/*last=*/true);
  if (error_ == 0 && ::fsync(fd_) != 0) error_ = last_error();
  if (::close(fd_) != 0 && error_ == 0) error_ = last_error();
  fd_ = -1;
  if (error_ != 0) {
    std::remove(temporary_.c_str());
    return write_error(path_, error_);
  }
  finished_ = true;
  return Status::Ok();
}

Status AtomicFile::commit() {
  if (Status s = finish(); !s.ok()) return s;
  finished_ = false;
  return put_in_place(temporary_, path_);
}

void AtomicFile::discard() {
  if (fd_ < 0 && !finished_) return;
  if (gzip_) gzip_->stop();  // it may still be writing to fd_
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  finished_ = false;
  std::remove(temporary_.c_str());
  buffer_.clear();
}

Status write_file(const std::string& path, std::string_view bytes) {
  AtomicFile file(path);
  if (Status s = file.open(); !s.ok()) return s;
  file.write(bytes);
  return file.commit();
}

}  // namespace loopscope

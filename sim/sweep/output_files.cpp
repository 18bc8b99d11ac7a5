#include "sim/sweep/output_files.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace loopscope {

namespace {
constexpr size_t kFlushBytes = 1 << 20;

std::string errno_text() { return std::strerror(errno); }
}  // namespace

OutputStream::~OutputStream() {
  if (file_) std::fclose(file_);
}

void OutputStream::write(std::string_view text) {
  buffer_.append(text);
  if (buffer_.size() >= kFlushBytes && file_) {
    if (error_ == 0 && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) {
      error_ = errno != 0 ? errno : EIO;
    }
    buffer_.clear();
  }
}

Status OutputStream::close() {
  if (!file_) return Status::Ok();
  if (error_ == 0 && !buffer_.empty() &&
      std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) {
    error_ = errno != 0 ? errno : EIO;
  }
  buffer_.clear();
  // On disk before the rename, so a crash cannot leave an empty file under the final name.
  if (error_ == 0 && (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0)) {
    error_ = errno != 0 ? errno : EIO;
  }
  if (std::fclose(file_) != 0 && error_ == 0) error_ = errno != 0 ? errno : EIO;
  file_ = nullptr;
  if (error_ != 0) {
    return Status::Error("cannot write " + path_ + ": " + std::strerror(error_));
  }
  return Status::Ok();
}

OutputFileSet::OutputFileSet(std::string dir) : dir_(std::move(dir)) {
  if (dir_.empty()) dir_ = ".";
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) dir_status_ = Status::Error(dir_ + ": cannot create the directory: " + ec.message());
}

OutputFileSet::~OutputFileSet() {
  if (committed_) return;
  streams_.clear();  // closes the files before they are removed
  for (const std::string& path : files_) std::remove((path + ".tmp").c_str());
}

std::string OutputFileSet::path_of(const std::string& name) const {
  return (std::filesystem::path(dir_) / name).string();
}

Status OutputFileSet::open_stream(const std::string& name, OutputStream** out) {
  if (!dir_status_.ok()) return dir_status_;
  const std::string path = path_of(name);
  std::FILE* f = std::fopen((path + ".tmp").c_str(), "wb");
  if (!f) return Status::Error("cannot write " + path + ": " + errno_text());
  files_.push_back(path);
  streams_.push_back(std::unique_ptr<OutputStream>(new OutputStream(path, f)));
  *out = streams_.back().get();
  return Status::Ok();
}

Status OutputFileSet::add(const std::string& name, std::string_view content) {
  OutputStream* stream = nullptr;
  if (Status s = open_stream(name, &stream); !s.ok()) return s;
  stream->write(content);
  return Status::Ok();
}

Status OutputFileSet::commit() {
  for (auto& stream : streams_) {
    if (Status s = stream->close(); !s.ok()) return s;  // the destructor removes the rest
  }
  for (size_t k = 0; k < files_.size(); ++k) {
    const std::string tmp = files_[k] + ".tmp";
    if (std::rename(tmp.c_str(), files_[k].c_str()) != 0) {
      const std::string why = errno_text();
      for (size_t j = k; j < files_.size(); ++j) std::remove((files_[j] + ".tmp").c_str());
      committed_ = true;
      return Status::Error(files_[k] + ": cannot rename " + tmp + " into place: " + why);
    }
  }
  committed_ = true;
  return Status::Ok();
}

}  // namespace loopscope

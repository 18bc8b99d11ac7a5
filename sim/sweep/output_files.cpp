#include "sim/sweep/output_files.h"

#include <filesystem>

namespace loopscope {

OutputFileSet::OutputFileSet(std::string dir) : dir_(std::move(dir)) {
  if (dir_.empty()) dir_ = ".";
  dir_status_ = create_directories(dir_);
}

// Unless committed, each stream's AtomicFile removes its temporary file.
OutputFileSet::~OutputFileSet() = default;

std::string OutputFileSet::path_of(const std::string& name) const {
  return (std::filesystem::path(dir_) / name).string();
}

Status OutputFileSet::open_stream(const std::string& name, OutputStream** out) {
  if (!dir_status_.ok()) return dir_status_;
  std::unique_ptr<OutputStream> stream(new OutputStream(path_of(name)));
  if (Status s = stream->file_.open(); !s.ok()) return s;
  streams_.push_back(std::move(stream));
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
  // Every file whole on disk before any is put in place: a full disk leaves none of them.
  for (auto& stream : streams_) {
    if (Status s = stream->file_.finish(); !s.ok()) return s;  // the rest are discarded
  }
  for (auto& stream : streams_) {
    if (Status s = stream->file_.commit(); !s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace loopscope

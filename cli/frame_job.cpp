#include "cli/frame_job.h"

#include <filesystem>
#include <system_error>

#include "sim/io/trace_format.h"
#include "sim/io/trace_writer.h"

namespace loopscope {

namespace fs = std::filesystem;

std::string path_relative_to(const std::string& path, const std::string& dir) {
  std::error_code ec;
  const fs::path rel = fs::relative(fs::absolute(path, ec), fs::absolute(dir, ec), ec);
  return ec || rel.empty() ? fs::absolute(path, ec).string() : rel.string();
}

std::string path_resolved_from(const std::string& path, const std::string& dir) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(dir) / path).lexically_normal().string();
}

std::string folder_of(const std::string& manifest_path) {
  const fs::path parent = fs::path(manifest_path).parent_path();
  return parent.empty() ? "." : parent.string();
}

Status write_job_manifest(const FrameJob& job, const std::vector<Sha256Digest>& digests,
                          const std::string& output) {
  FrameManifest m;
  m.command = job.command;
  std::string base = output;
  while (base.size() > 1 && base.back() == '/') base.pop_back();
  m.output = fs::path(base).filename().string();
  m.source_json = job.source_json;
  m.options_json = job.options_json;
  m.width = job.width;
  m.height = job.height;
  m.fps = job.fps;
  m.frames.resize(job.times.size());
  for (size_t k = 0; k < m.frames.size(); ++k) {
    m.frames[k] = {static_cast<int>(k), job.times[k], job.parts[k],
                   k < digests.size() ? digests[k] : Sha256Digest{}};
  }
  return write_frame_manifest(frame_manifest_path(output), m);
}

TraceDigest::TraceDigest(const std::string& header_line) {
  hash_.update(header_line);
  hash_.update("\n");
}

void TraceDigest::on_event(const Event& e) {
  line_.clear();
  append_event_line(&line_, e);
  line_ += '\n';
  hash_.update(line_);
}

Sha256Digest TraceDigest::finish(const RunMetrics& metrics) {
  hash_.update(trace_summary(metrics));
  hash_.update("\n");
  return hash_.finish();
}

}  // namespace loopscope

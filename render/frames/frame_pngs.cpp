#include "render/frames/frame_pngs.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "render/png/png_io.h"
#include "sim/base/file_io.h"
#include "sim/base/output_folder.h"

namespace loopscope {

std::string frame_file_name(int index, int count) {
  int digits = 5;
  for (int n = count - 1; n >= 100000; n /= 10) ++digits;
  char buf[48];
  std::snprintf(buf, sizeof buf, "frame_%0*d.png", digits, index);
  return buf;
}

bool is_frame_file_name(std::string_view name) {
  constexpr std::string_view kPrefix = "frame_", kSuffix = ".png";
  if (name.size() <= kPrefix.size() + kSuffix.size() || !name.starts_with(kPrefix) ||
      !name.ends_with(kSuffix)) {
    return false;
  }
  const std::string_view digits = name.substr(kPrefix.size(), name.size() - 10);
  return std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
}

Status prepare_frame_folder(const std::string& dir, bool overwrite) {
  return prepare_output_folder(dir, overwrite, is_frame_file_name,
                               "an earlier run's frames would mix with these");
}

Status write_frame_pngs(const Timeline& timeline, const FontSet& fonts,
                        const FrameSequenceOptions& options, const FramePlan& plan, int workers,
                        const std::string& dir,
                        const std::function<void(int written, int total)>& progress,
                        FrameDigests* digests) {
  if (Status s = create_directories(dir); !s.ok()) return s;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    return Status::IoError("cannot create the directory " + dir + ": a file is in the way");
  }
  return render_frame_sequence(
      timeline, fonts, options, plan, workers, [&](int index, const RgbaImage& image) {
        const std::string path =
            (std::filesystem::path(dir) / frame_file_name(index, plan.count)).string();
        if (Status s = write_png(image, path); !s.ok()) return s;
        if (digests) digests->set(index, rgba_digest(image));
        if (progress) progress(index + 1, plan.count);
        return Status::Ok();
      });
}

}  // namespace loopscope

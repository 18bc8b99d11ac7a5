#include "render/frames/story_video.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace loopscope {

const char* story_part_name(StoryPart part) {
  switch (part) {
    case StoryPart::kTitle:
      return "title";
    case StoryPart::kClip:
      return "clip";
    case StoryPart::kEnd:
      return "end";
  }
  return "clip";
}

StoryPart StoryVideoPlan::part(int index) const {
  if (index < card_frames) return StoryPart::kTitle;
  if (index < card_frames + clip.count) return StoryPart::kClip;
  return StoryPart::kEnd;
}

double StoryVideoPlan::time(int index) const {
  switch (part(index)) {
    case StoryPart::kTitle:
      return clip.time(0);
    case StoryPart::kEnd:
      return clip.time(clip.count - 1);
    case StoryPart::kClip:
      break;
  }
  return clip.time(index - card_frames);
}

int StoryVideoPlan::first_frame_at(double t) const {
  // The guess from the division, then exact against the times the frames are drawn at.
  int j = 0;
  if (clip.step_s > 0) {
    const double guess = std::ceil((t - clip.from_s) / clip.step_s) - 1.0;
    j = static_cast<int>(std::clamp(guess, 0.0, static_cast<double>(clip.count)));
  }
  while (j > 0 && clip.time(j - 1) >= t) --j;
  while (j < clip.count && clip.time(j) < t) ++j;
  return card_frames + j;
}

StoryVideoPlan plan_story_video(const FramePlan& clip, double fps, double card_s) {
  StoryVideoPlan p;
  p.clip = clip;
  p.fps = fps;
  p.card_frames = static_cast<int>(std::lround(std::max(0.0, card_s) * fps));
  return p;
}

std::vector<StoryCue> story_cues(const StoryVideoPlan& plan,
                                 const std::vector<StoryCaption>& captions,
                                 const std::string& prefix, const std::string& settings) {
  const int clip_end = plan.card_frames + plan.clip.count;
  std::vector<StoryCue> cues;
  for (size_t k = 0; k < captions.size(); ++k) {
    const int first = plan.first_frame_at(captions[k].t);
    const int end = k + 1 < captions.size() ? plan.first_frame_at(captions[k + 1].t) : clip_end;
    if (first >= std::min(end, clip_end)) continue;  // no frame shows it
    cues.push_back({first, std::min(end, clip_end), prefix + captions[k].text, settings});
  }
  return cues;
}

std::string webvtt_timestamp(const StoryVideoPlan& plan, int frame) {
  // Milliseconds, rounded up: frame / fps as a fraction, exactly.
  const double fps = plan.fps;
  const auto ms = static_cast<long long>(std::ceil(frame * 1000.0 / fps - 1e-6));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02lld:%02lld:%02lld.%03lld", ms / 3600000, ms / 60000 % 60,
                ms / 1000 % 60, ms % 1000);
  return buf;
}

std::string webvtt_text(const StoryVideoPlan& plan, std::vector<StoryCue> cues) {
  std::stable_sort(cues.begin(), cues.end(), [](const StoryCue& a, const StoryCue& b) {
    return a.first_frame < b.first_frame;
  });
  std::string out = "WEBVTT\n";
  for (size_t k = 0; k < cues.size(); ++k) {
    const StoryCue& c = cues[k];
    out += "\n" + std::to_string(k + 1) + "\n" + webvtt_timestamp(plan, c.first_frame) + " --> " +
           webvtt_timestamp(plan, c.end_frame);
    if (!c.settings.empty()) out += " " + c.settings;
    // A cue's text may not hold "-->" nor a blank line; ours never do, and '&' and '<' are
    // escaped as the format asks.
    std::string text;
    for (char ch : c.text) {
      if (ch == '&') {
        text += "&amp;";
      } else if (ch == '<') {
        text += "&lt;";
      } else if (ch == '\n') {
        text += ' ';
      } else {
        text += ch;
      }
    }
    out += "\n" + text + "\n";
  }
  return out;
}

std::string webvtt_path(const std::string& video_path) { return video_path + ".vtt"; }

}  // namespace loopscope

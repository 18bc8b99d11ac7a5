#pragma once
// A loop video that tells its story (docs/rendering.md, "The story of a loop"): a title card
// held for 2 s, the clip's frames with their story layer (render/scene/story_overlay.h), an
// end card held for 2 s; and the same captions as WebVTT subtitles beside the MP4
// (`loop.mp4.vtt`), cue times in video time, so a page or a player shows or searches them.
//
//   frames [0, card)               title card (sim time: the clip's first)
//   frames [card, card + clip)     the clip: frame card + j at clip.time(j)
//   frames [card + clip, count)    end card (sim time: the clip's last)
//
// A caption is on screen from the first clip frame at or after its event to the first frame
// of the next caption (or the end card): its cue spans exactly those frames.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "render/frames/frame_sequence.h"
#include "render/frames/frame_source_video.h"
#include "render/scene/story_captions.h"
#include "render/scene/story_cards.h"

namespace loopscope {

enum class StoryPart { kTitle, kClip, kEnd };
const char* story_part_name(StoryPart part);  // "title", "clip", "end"

struct StoryVideoPlan {
  FramePlan clip;
  int card_frames = 0;  // each card's
  double fps = 30.0;
  int count() const { return clip.count + 2 * card_frames; }
  StoryPart part(int index) const;
  double time(int index) const;  // the sim time frame `index` shows
  // The first frame (of the whole video) whose clip time is >= t; the end card's first frame
  // when none is.
  int first_frame_at(double t) const;
  double video_time(int frame) const { return frame / fps; }
};

// The clip between two cards of `card_s` video seconds each (rounded to whole frames).
StoryVideoPlan plan_story_video(const FramePlan& clip, double fps, double card_s = 2.0);

struct StoryCue {
  int first_frame = 0, end_frame = 0;  // on screen in [first_frame, end_frame)
  std::string text;
  std::string settings;  // WebVTT cue settings ("position:25%"), may be empty
};

// The cues of `captions` in `plan`: one per caption that some clip frame shows, `prefix`
// before each text ("Config 4: "). Captions superseded before any frame shows them (all but
// the last before the clip, two within one frame) have no cue.
std::vector<StoryCue> story_cues(const StoryVideoPlan& plan,
                                 const std::vector<StoryCaption>& captions,
                                 const std::string& prefix = "", const std::string& settings = "");

// "00:01:02.034": a frame's start, rounded up to the millisecond so the cue never starts
// in the frame before.
std::string webvtt_timestamp(const StoryVideoPlan& plan, int frame);
// The WebVTT file: "WEBVTT", then the cues in order of start (stable), numbered from 1.
std::string webvtt_text(const StoryVideoPlan& plan, std::vector<StoryCue> cues);

// The subtitles' file beside a video: "<video>.vtt".
std::string webvtt_path(const std::string& video_path);

// A story video's frames from a renderer with render_at(t, image) and render_card(card,
// image): SequenceFrameRenderer (one run) or SideBySideRenderer (two). Each card's frames
// repeat one image (FrameSource::repeat_key), drawn once per worker.
template <class Renderer>
class StoryVideoSource final : public FrameSource {
 public:
  StoryVideoSource(std::unique_ptr<Renderer> renderer, const StoryVideoPlan& plan)
      : renderer_(std::move(renderer)), plan_(plan) {}
  Status render(int index, RgbaImage* out) override {
    switch (plan_.part(index)) {
      case StoryPart::kTitle:
        return renderer_->render_card(StoryCard::kTitle, out);
      case StoryPart::kEnd:
        return renderer_->render_card(StoryCard::kEnd, out);
      case StoryPart::kClip:
        break;
    }
    return renderer_->render_at(plan_.time(index), out);
  }
  int64_t repeat_key(int index) const override {
    const StoryPart p = plan_.part(index);
    return p == StoryPart::kTitle ? 0 : p == StoryPart::kEnd ? 1 : -1;
  }

 private:
  std::unique_ptr<Renderer> renderer_;
  StoryVideoPlan plan_;
};

}  // namespace loopscope

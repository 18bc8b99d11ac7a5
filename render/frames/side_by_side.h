#pragma once
// Two runs of one scenario draw, side by side in one frame, at the same sim time: the
// left half shows one timeline, the right half the other, each under its caption
// (`loopscope render loop --side-by-side`: Config 4 beside Config 6). Each half is
// exactly the frame that timeline gives alone at the half's size, so both halves follow
// the same vehicle through the same camera rules and their HUD clocks always agree.
//
//   +--------------------+--------------------+
//   |   left caption     |   right caption    |  caption band
//   +--------------------+--------------------+
//   | left frame at t    | right frame at t   |
//   +--------------------+--------------------+

#include <functional>
#include <memory>
#include <string>

#include "render/draw/image.h"
#include "render/frames/frame.h"
#include "render/frames/frame_renderer.h"
#include "render/frames/frame_sequence.h"
#include "replay/timeline.h"
#include "sim/base/status.h"

namespace loopscope {

struct SideBySideLayout {
  int caption_height = 0;  // the band along the top
  int left_width = 0;      // the left half: x in [0, left_width)
  int right_width = 0;     // the right half: x in [left_width, width)
  int half_height = 0;     // both halves: y in [caption_height, height)
};

// The layout of a `width` x `height` frame. REQUIRES: width >= 2, height >= 2.
SideBySideLayout side_by_side_layout(int width, int height);

struct SideBySideOptions {
  int width = 1920, height = 600;  // the whole frame
  std::string left_caption, right_caption;
  // Each half's story layer (render/scene/story_overlay.h): its own run's captions, cards and
  // arrival; null: the half's plain frame.
  std::shared_ptr<const FrameStory> left_story, right_story;
};

// Draws the composed frames. Owns one frame renderer (a GL context or a Cairo canvas)
// that draws both halves and the captions: make one per thread, on that thread.
class SideBySideRenderer {
 public:
  // `left` and `right` must outlive the renderer. `half` gives what each half draws
  // (follow, zoom, focus, trails, HUD) and with which backend; its size is replaced by
  // the halves'. Errors: a frame too small for a caption band and two halves, no GL.
  static Status create(const Timeline& left, const Timeline& right, const FontSet& fonts,
                       const FrameSequenceOptions& half, const SideBySideOptions& options,
                       std::unique_ptr<SideBySideRenderer>* out);
  ~SideBySideRenderer();

  // The frame at sim time t, both halves at t, into *out (reusing its buffer).
  Status render_at(double t, RgbaImage* out);
  // Both halves' title or end cards under the caption band. REQUIRES: both stories.
  Status render_card(StoryCard card, RgbaImage* out);

  const SideBySideLayout& layout() const { return layout_; }
  // What each half is drawn with (the left half's size): a SequenceFrameRenderer made
  // with these draws the left half's pixels alone.
  const FrameSequenceOptions& left_options() const { return left_options_; }
  const FrameSequenceOptions& right_options() const { return right_options_; }
  // What the last render_at drew in each half (their scenes hold the sim clock).
  const FrameBuilder& left() const { return left_; }
  const FrameBuilder& right() const { return right_; }

 private:
  SideBySideRenderer(const Timeline& left, const Timeline& right, const FontSet& fonts);
  Status draw_captions(const FontSet& fonts, const SideBySideOptions& options);
  // Draws the band, then each half from `build` (the builder, its options, the layers).
  Status compose(const std::function<void(FrameBuilder&, const FrameOptions&, FrameLayers*)>& build,
                 RgbaImage* out);

  SideBySideLayout layout_;
  FrameSequenceOptions left_options_, right_options_;
  FrameBuilder left_, right_;
  FrameLayers layers_;
  std::unique_ptr<FrameRenderer> renderer_;
  RgbaImage captions_;  // the band, drawn once
  RgbaImage half_;      // a half, before it is copied into the frame
};

}  // namespace loopscope

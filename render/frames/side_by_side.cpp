#include "render/frames/side_by_side.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "render/draw/font.h"

namespace loopscope {

namespace {

constexpr Color kBand = Color::rgb(0x1F2933);  // dark slate: reads as a title, not map
constexpr Color kCaption = Color::rgb(0xFFFFFF);
constexpr Color kDivider = Color::rgb(0x6B7785);

// Copies `src` into `dst` with its top-left corner at (x, y). REQUIRES: it fits.
void blit(const RgbaImage& src, int x, int y, RgbaImage* dst) {
  const size_t row = static_cast<size_t>(src.width) * 4;
  for (int r = 0; r < src.height; ++r) std::memcpy(dst->at(x, y + r), src.at(0, r), row);
}

// One caption centred in [x, x + width) of the band, shrunk to fit (to 55% at least),
// clipped to its half whatever its size.
void add_caption(const std::string& text, double x, double width, double band, const FontSet& fonts,
                 DrawList* out) {
  if (text.empty()) return;
  const Font& font = fonts.get(FontWeight::kBold);
  const double full = std::max(6.0, 0.46 * band);
  double size = full;
  const double room = 0.94 * width;
  const double w = font.text_width(text, size);
  if (w > room) size = std::max(0.55 * full, size * room / w);
  out->add(PushClip{Rect{x, 0.0, width, band}});
  out->add(text_shape(text, Point{x + 0.5 * width, 0.5 * band}, size, kCaption, HAlign::kCenter,
                      VAlign::kMiddle, FontWeight::kBold));
  out->add(PopClip{});
}

}  // namespace

SideBySideLayout side_by_side_layout(int width, int height) {
  SideBySideLayout l;
  l.caption_height = std::clamp(static_cast<int>(std::lround(0.08 * height)), 1, height - 1);
  l.caption_height = std::max(l.caption_height, std::min(12, height / 3));
  l.left_width = width / 2;
  l.right_width = width - l.left_width;
  l.half_height = height - l.caption_height;
  return l;
}

SideBySideRenderer::SideBySideRenderer(const Timeline& left, const Timeline& right,
                                       const FontSet& fonts)
    : left_(left, fonts), right_(right, fonts) {}

SideBySideRenderer::~SideBySideRenderer() = default;

Status SideBySideRenderer::create(const Timeline& left, const Timeline& right, const FontSet& fonts,
                                  const FrameSequenceOptions& half,
                                  const SideBySideOptions& options,
                                  std::unique_ptr<SideBySideRenderer>* out) {
  if (options.width < 2 || options.height < 3) {
    return Status::InvalidArgument("a side-by-side frame needs at least 2x3 pixels; got " +
                                   std::to_string(options.width) + "x" +
                                   std::to_string(options.height));
  }
  std::unique_ptr<SideBySideRenderer> r(new SideBySideRenderer(left, right, fonts));
  r->layout_ = side_by_side_layout(options.width, options.height);
  r->left_options_ = half;
  r->left_options_.frame.width = r->layout_.left_width;
  r->left_options_.frame.height = r->layout_.half_height;
  r->right_options_ = r->left_options_;
  r->right_options_.frame.width = r->layout_.right_width;
  if (options.left_story) r->left_options_.frame.story = options.left_story;
  if (options.right_story) r->right_options_.frame.story = options.right_story;
  if (Status s = FrameRenderer::create(half.backend, fonts, half.gl, &r->renderer_); !s.ok()) {
    return s;
  }
  if (Status s = r->draw_captions(fonts, options); !s.ok()) return s;
  *out = std::move(r);
  return Status::Ok();
}

Status SideBySideRenderer::draw_captions(const FontSet& fonts, const SideBySideOptions& options) {
  const double width = options.width, band = layout_.caption_height;
  FrameLayers& c = layers_;
  c.shapes = DrawList{};
  c.text = DrawList{};
  c.shapes.width = c.text.width = width;
  c.shapes.height = c.text.height = band;
  c.shapes.background = kBand;
  c.text.background = kNoColor;
  const double split = layout_.left_width;
  c.shapes.add(line_shape(Point{split, 0.0}, Point{split, band},
                          solid_stroke(kDivider, std::max(1.0, 0.04 * band))));
  add_caption(options.left_caption, 0.0, split, band, fonts, &c.text);
  add_caption(options.right_caption, split, width - split, band, fonts, &c.text);
  return renderer_->render(c, &captions_);
}

Status SideBySideRenderer::compose(
    const std::function<void(FrameBuilder&, const FrameOptions&, FrameLayers*)>& build,
    RgbaImage* out) {
  const int width = layout_.left_width + layout_.right_width;
  const int height = layout_.caption_height + layout_.half_height;
  if (out->width != width || out->height != height) *out = RgbaImage(width, height);
  blit(captions_, 0, 0, out);
  build(left_, left_options_.frame, &layers_);
  if (Status s = renderer_->render(layers_, &half_); !s.ok()) return s;
  blit(half_, 0, layout_.caption_height, out);
  build(right_, right_options_.frame, &layers_);
  if (Status s = renderer_->render(layers_, &half_); !s.ok()) return s;
  blit(half_, layout_.left_width, layout_.caption_height, out);
  return Status::Ok();
}

Status SideBySideRenderer::render_at(double t, RgbaImage* out) {
  // Both halves at the same t: the two runs stay in step frame by frame.
  return compose([t](FrameBuilder& b, const FrameOptions& o, FrameLayers* l) { b.build(t, o, l); },
                 out);
}

Status SideBySideRenderer::render_card(StoryCard card, RgbaImage* out) {
  return compose(
      [card](FrameBuilder& b, const FrameOptions& o, FrameLayers* l) { b.build_card(card, o, l); },
      out);
}

}  // namespace loopscope

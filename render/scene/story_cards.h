#pragma once
// The title and end cards of a loop video (docs/rendering.md, "The story of a loop"): 2 s
// at the start saying who is followed under which configuration, among which obstacles, of
// which draw; 2 s at the end saying how it went. Drawn as draw lists on a page of the frame's
// size, so both backends draw them and a side-by-side half gets its own.

#include "render/draw/draw_list.h"
#include "render/draw/font.h"
#include "render/scene/story_captions.h"

namespace loopscope {

enum class StoryCard { kTitle, kEnd };

// Appends `card` on a `width` x `height` page: the panel to `shapes` (with an accent rule in
// the followed vehicle's colour), the text, centred and shrunk to fit, to `text`.
void append_story_card(const StoryCardText& card, Color accent, double width, double height,
                       const FontSet& fonts, DrawList* shapes, DrawList* text);

}  // namespace loopscope

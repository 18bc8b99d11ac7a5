#include "render/scene/story_cards.h"

#include <algorithm>

namespace loopscope {

namespace {
constexpr Color kCard = Color::rgb(0x1F2933);  // the side-by-side caption band's slate
constexpr Color kTitle = Color::rgb(0xFFFFFF);
constexpr Color kLine = Color::rgb(0xC9D1DA);
}  // namespace

void append_story_card(const StoryCardText& card, Color accent, double width, double height,
                       const FontSet& fonts, DrawList* shapes, DrawList* text) {
  RectShape panel;
  panel.rect = {0, 0, width, height};
  panel.fill = kCard;
  shapes->add(panel);
  const double room = 0.88 * width;
  const auto fit = [&](const std::string& s, double size, FontWeight w) {
    const double tw = fonts.get(w).text_width(s, size);
    return tw > room && tw > 0 ? size * room / tw : size;
  };
  const double base = std::min(height, 1.6 * width) / 18.0;
  double title = fit(card.title, 1.45 * base, FontWeight::kBold);
  double line = base * 0.85;
  for (const std::string& l : card.lines)
    line = std::min(line, fit(l, base * 0.85, FontWeight::kRegular));
  const double gap = 0.55 * line;
  const double block = title + 0.9 * title + static_cast<double>(card.lines.size()) * (line + gap);
  double y = 0.5 * (height - block);
  text->add(text_shape(card.title, {0.5 * width, y}, title, kTitle, HAlign::kCenter, VAlign::kTop,
                       FontWeight::kBold));
  y += title + 0.35 * title;
  const double rule = std::min(0.3 * width, 6.0 * title);
  RectShape accent_rule;
  accent_rule.rect = {0.5 * (width - rule), y, rule, std::max(1.0, 0.12 * title)};
  accent_rule.fill = accent;
  shapes->add(accent_rule);
  y += 0.55 * title;
  for (const std::string& l : card.lines) {
    TextShape s;
    s.text = l;
    s.position = {0.5 * width, y};
    s.size = line;
    s.color = kLine;
    s.halign = HAlign::kCenter;
    s.valign = VAlign::kTop;
    text->add(s);
    y += line + gap;
  }
}

}  // namespace loopscope

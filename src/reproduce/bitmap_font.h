#pragma once
// A tiny built-in 5x7 bitmap font for labels on contact sheets, so a preview
// needs no font files: digits, A-Z (lower case is drawn as upper case), space
// and - : . / = + _ %. Other characters are drawn as '?'.
#include <cstdint>
#include <string>

#include "util/image.h"

namespace grasptune {

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = 6;

struct Rgb {
  uint8_t r = 255, g = 255, b = 255;
};

bool HasGlyph(char c);
// Row bits of a glyph, top row first; bit 4 is the leftmost column.
const uint8_t* GlyphRows(char c);
// Width in pixels of `text` drawn at `scale` (no trailing gap).
int TextWidth(const std::string& text, int scale = 1);
// Draws `text` with its top-left corner at (x, y); clipped to the image.
void DrawText(RgbImage& image, int x, int y, const std::string& text, Rgb color, int scale = 1);
// Fills the w x h rectangle with its top-left corner at (x0, y0); clipped to
// the image.
void FillRect(RgbImage& image, int x0, int y0, int w, int h, Rgb color);

}  // namespace grasptune

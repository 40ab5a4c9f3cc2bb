#pragma once
// A fixed 5x7 bitmap font for labelling rasters (map rows and columns, plot axes and legends).
// Glyphs exist for printable ASCII (32..126); any other code point of the UTF-8 text is drawn as
// one replacement glyph, so a label stays as many glyphs long as it has characters. All drawing is
// clipped to the image.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "render/image.h"

namespace vp {

inline constexpr int glyph_width = 5;
inline constexpr int glyph_height = 7;
inline constexpr int glyph_advance = glyph_width + 1;  ///< one blank column between glyphs

/// The rows of a glyph, top first; bit 4 of a row is its leftmost pixel. Code points outside
/// 32..126 give the replacement glyph.
std::array<std::uint8_t, glyph_height> glyph_rows(char32_t code_point);

/// Number of glyphs `text` draws as: its UTF-8 code points, each malformed byte counting as one.
int text_length(std::string_view text);

/// Width in pixels of `text` drawn horizontally (its height when drawn vertically).
int text_width(std::string_view text, int scale = 1);

/// Height in pixels of a line of text (its width when drawn vertically).
int text_height(int scale = 1);

/// Draws `text` left to right with the top-left corner of its box at (x, y); each font pixel is
/// a `scale` x `scale` square.
void draw_text(Image& image, int x, int y, std::string_view text, Rgb8 color, int scale = 1);

/// Draws `text` rotated 90 degrees counterclockwise, reading bottom to top (as column labels do),
/// inside the box text_height(scale) wide and text_width(text, scale) tall whose top-left corner
/// is (x, y).
void draw_text_vertical(Image& image, int x, int y, std::string_view text, Rgb8 color,
                        int scale = 1);

/// `text` cut to at most `max_length` glyphs by replacing its middle with "...", keeping its start
/// and its end; never splits a UTF-8 sequence.
std::string truncate_text(std::string_view text, int max_length);

}  // namespace vp

#include "render/bitmap_font.h"

#include <algorithm>
#include <vector>

namespace vp {

namespace {

// One string per glyph of ASCII 32..126: seven rows of five pixels ('#' lit), rows separated by
// a space, so each glyph reads as the picture it draws.
constexpr const char* glyph_art[] = {
    "..... ..... ..... ..... ..... ..... .....",  // space
    "..#.. ..#.. ..#.. ..#.. ..#.. ..... ..#..",  // !
    ".#.#. .#.#. ..... ..... ..... ..... .....",  // "
    ".#.#. .#.#. ##### .#.#. ##### .#.#. .#.#.",  // #
    "..#.. .#### #.#.. .###. ..#.# ####. ..#..",  // $
    "##... ##..# ...#. ..#.. .#... #..## ...##",  // %
    ".##.. #..#. #.#.. .#... #.#.# #..#. .##.#",  // &
    "..#.. ..#.. ..... ..... ..... ..... .....",  // '
    "...#. ..#.. .#... .#... .#... ..#.. ...#.",  // (
    ".#... ..#.. ...#. ...#. ...#. ..#.. .#...",  // )
    "..... ..#.. #.#.# .###. #.#.# ..#.. .....",  // *
    "..... ..#.. ..#.. ##### ..#.. ..#.. .....",  // +
    "..... ..... ..... ..... .##.. ..#.. .#...",  // ,
    "..... ..... ..... ##### ..... ..... .....",  // -
    "..... ..... ..... ..... ..... .##.. .##..",  // .
    "..... ....# ...#. ..#.. .#... #.... .....",  // /
    ".###. #...# #..## #.#.# ##..# #...# .###.",  // 0
    "..#.. .##.. ..#.. ..#.. ..#.. ..#.. .###.",  // 1
    ".###. #...# ....# ...#. ..#.. .#... #####",  // 2
    "##### ...#. ..#.. ...#. ....# #...# .###.",  // 3
    "...#. ..##. .#.#. #..#. ##### ...#. ...#.",  // 4
    "##### #.... ####. ....# ....# #...# .###.",  // 5
    "..##. .#... #.... ####. #...# #...# .###.",  // 6
    "##### ....# ...#. ..#.. .#... .#... .#...",  // 7
    ".###. #...# #...# .###. #...# #...# .###.",  // 8
    ".###. #...# #...# .#### ....# ...#. .##..",  // 9
    "..... .##.. .##.. ..... .##.. .##.. .....",  // :
    "..... .##.. .##.. ..... .##.. ..#.. .#...",  // ;
    "...#. ..#.. .#... #.... .#... ..#.. ...#.",  // <
    "..... ..... ##### ..... ##### ..... .....",  // =
    ".#... ..#.. ...#. ....# ...#. ..#.. .#...",  // >
    ".###. #...# ....# ...#. ..#.. ..... ..#..",  // ?
    ".###. #...# ....# .##.# #.#.# #.#.# .###.",  // @
    ".###. #...# #...# ##### #...# #...# #...#",  // A
    "####. #...# #...# ####. #...# #...# ####.",  // B
    ".###. #...# #.... #.... #.... #...# .###.",  // C
    "###.. #..#. #...# #...# #...# #..#. ###..",  // D
    "##### #.... #.... ####. #.... #.... #####",  // E
    "##### #.... #.... ####. #.... #.... #....",  // F
    ".###. #...# #.... #.### #...# #...# .####",  // G
    "#...# #...# #...# ##### #...# #...# #...#",  // H
    ".###. ..#.. ..#.. ..#.. ..#.. ..#.. .###.",  // I
    "..### ...#. ...#. ...#. ...#. #..#. .##..",  // J
    "#...# #..#. #.#.. ##... #.#.. #..#. #...#",  // K
    "#.... #.... #.... #.... #.... #.... #####",  // L
    "#...# ##.## #.#.# #.#.# #...# #...# #...#",  // M
    "#...# #...# ##..# #.#.# #..## #...# #...#",  // N
    ".###. #...# #...# #...# #...# #...# .###.",  // O
    "####. #...# #...# ####. #.... #.... #....",  // P
    ".###. #...# #...# #...# #.#.# #..#. .##.#",  // Q
    "####. #...# #...# ####. #.#.. #..#. #...#",  // R
    ".#### #.... #.... .###. ....# ....# ####.",  // S
    "##### ..#.. ..#.. ..#.. ..#.. ..#.. ..#..",  // T
    "#...# #...# #...# #...# #...# #...# .###.",  // U
    "#...# #...# #...# #...# #...# .#.#. ..#..",  // V
    "#...# #...# #...# #.#.# #.#.# #.#.# .#.#.",  // W
    "#...# #...# .#.#. ..#.. .#.#. #...# #...#",  // X
    "#...# #...# .#.#. ..#.. ..#.. ..#.. ..#..",  // Y
    "##### ....# ...#. ..#.. .#... #.... #####",  // Z
    ".###. .#... .#... .#... .#... .#... .###.",  // [
    "..... #.... .#... ..#.. ...#. ....# .....",  // backslash
    ".###. ...#. ...#. ...#. ...#. ...#. .###.",  // ]
    "..#.. .#.#. #...# ..... ..... ..... .....",  // ^
    "..... ..... ..... ..... ..... ..... #####",  // _
    ".#... ..#.. ..... ..... ..... ..... .....",  // `
    "..... ..... .###. ....# .#### #...# .####",  // a
    "#.... #.... #.##. ##..# #...# #...# ####.",  // b
    "..... ..... .###. #.... #.... #...# .###.",  // c
    "....# ....# .##.# #..## #...# #...# .####",  // d
    "..... ..... .###. #...# ##### #.... .###.",  // e
    "..##. .#..# .#... ###.. .#... .#... .#...",  // f
    "..... .#### #...# #...# .#### ....# .###.",  // g
    "#.... #.... #.##. ##..# #...# #...# #...#",  // h
    "..#.. ..... .##.. ..#.. ..#.. ..#.. .###.",  // i
    "...#. ..... ..##. ...#. ...#. #..#. .##..",  // j
    "#.... #.... #..#. #.#.. ##... #.#.. #..#.",  // k
    ".##.. ..#.. ..#.. ..#.. ..#.. ..#.. .###.",  // l
    "..... ..... ##.#. #.#.# #.#.# #...# #...#",  // m
    "..... ..... #.##. ##..# #...# #...# #...#",  // n
    "..... ..... .###. #...# #...# #...# .###.",  // o
    "..... ..... ####. #...# ####. #.... #....",  // p
    "..... ..... .##.# #..## .#### ....# ....#",  // q
    "..... ..... #.##. ##..# #.... #.... #....",  // r
    "..... ..... .###. #.... .###. ....# ####.",  // s
    ".#... .#... ###.. .#... .#... .#..# ..##.",  // t
    "..... ..... #...# #...# #...# #..## .##.#",  // u
    "..... ..... #...# #...# #...# .#.#. ..#..",  // v
    "..... ..... #...# #...# #.#.# #.#.# .#.#.",  // w
    "..... ..... #...# .#.#. ..#.. .#.#. #...#",  // x
    "..... ..... #...# #...# .#### ....# .###.",  // y
    "..... ..... ##### ...#. ..#.. .#... #####",  // z
    "...#. ..#.. ..#.. .#... ..#.. ..#.. ...#.",  // {
    "..#.. ..#.. ..#.. ..#.. ..#.. ..#.. ..#..",  // |
    ".#... ..#.. ..#.. ...#. ..#.. ..#.. .#...",  // }
    "..... ..... .#... #.#.# ...#. ..... .....",  // ~
};
constexpr int first_glyph = 32, glyph_count = 95;
static_assert(std::size(glyph_art) == glyph_count);

using Rows = std::array<std::uint8_t, glyph_height>;

// Rows of one art string; a malformed string fails the constant evaluation below, i.e. the build.
constexpr Rows parse_glyph(const char* art) {
  Rows rows{};
  for (int row = 0; row < glyph_height; ++row) {
    for (int column = 0; column < glyph_width; ++column) {
      const char c = art[row * (glyph_width + 1) + column];
      if (c != '#' && c != '.') throw "glyph art: pixels are '#' or '.'";
      if (c == '#') rows[row] |= static_cast<std::uint8_t>(1u << (glyph_width - 1 - column));
    }
    const char end = art[row * (glyph_width + 1) + glyph_width];
    if (end != (row + 1 == glyph_height ? '\0' : ' ')) throw "glyph art: 7 rows of 5 pixels";
  }
  return rows;
}

constexpr std::array<Rows, glyph_count> parse_font() {
  std::array<Rows, glyph_count> table{};
  for (int i = 0; i < glyph_count; ++i) table[i] = parse_glyph(glyph_art[i]);
  return table;
}

constexpr std::array<Rows, glyph_count> font = parse_font();

// The replacement glyph: an inverted '?', so a character the font lacks is visibly not a '?'.
constexpr Rows replacement = [] {
  Rows rows = font['?' - first_glyph];
  for (auto& row : rows) row = static_cast<std::uint8_t>(~row & 0x1f);
  return rows;
}();

// Decodes the code point starting at byte `i`, returning its length in bytes. A lead byte takes
// the continuation bytes that follow it (at most as many as it announces); a stray continuation
// or invalid byte is a code point of its own (U+FFFD), so every byte belongs to exactly one glyph.
std::size_t decode(std::string_view text, std::size_t i, char32_t& code_point) {
  const auto byte = static_cast<unsigned char>(text[i]);
  int extra = 0;
  char32_t value = 0xfffd;
  if (byte < 0x80) {
    code_point = byte;
    return 1;
  }
  if ((byte & 0xe0) == 0xc0) extra = 1, value = byte & 0x1f;
  if ((byte & 0xf0) == 0xe0) extra = 2, value = byte & 0x0f;
  if ((byte & 0xf8) == 0xf0) extra = 3, value = byte & 0x07;
  std::size_t length = 1;
  for (; extra > 0 && i + length < text.size(); --extra, ++length) {
    const auto next = static_cast<unsigned char>(text[i + length]);
    if ((next & 0xc0) != 0x80) break;
    value = (value << 6) | (next & 0x3f);
  }
  // Overlong forms of ASCII are malformed too, not a way to spell a printable glyph.
  code_point = extra == 0 && length > 1 && value >= 0x80 ? value : 0xfffd;
  return length;
}

// Calls put(u, v) for every lit font pixel of `text`, u along the text and v down its glyphs.
template <class Put>
void for_each_pixel(std::string_view text, int scale, Put put) {
  int u0 = 0;
  for (std::size_t i = 0; i < text.size();) {
    char32_t code_point = 0;
    i += decode(text, i, code_point);
    const Rows rows = glyph_rows(code_point);
    for (int row = 0; row < glyph_height; ++row) {
      for (int column = 0; column < glyph_width; ++column) {
        if (((rows[row] >> (glyph_width - 1 - column)) & 1u) == 0) continue;
        for (int dv = 0; dv < scale; ++dv) {
          for (int du = 0; du < scale; ++du) put(u0 + column * scale + du, row * scale + dv);
        }
      }
    }
    u0 += glyph_advance * scale;
  }
}

void put_clipped(Image& image, int x, int y, Rgb8 color) {
  if (x >= 0 && y >= 0 && x < image.width && y < image.height) image.set(x, y, color);
}

}  // namespace

std::array<std::uint8_t, glyph_height> glyph_rows(char32_t code_point) {
  if (code_point < first_glyph || code_point >= first_glyph + glyph_count) return replacement;
  return font[code_point - first_glyph];
}

int text_length(std::string_view text) {
  int n = 0;
  char32_t code_point = 0;
  for (std::size_t i = 0; i < text.size(); ++n) i += decode(text, i, code_point);
  return n;
}

int text_width(std::string_view text, int scale) {
  const int n = text_length(text);
  return n == 0 ? 0 : (n * glyph_advance - 1) * scale;
}

int text_height(int scale) {
  return glyph_height * scale;
}

void draw_text(Image& image, int x, int y, std::string_view text, Rgb8 color, int scale) {
  for_each_pixel(text, std::max(1, scale),
                 [&](int u, int v) { put_clipped(image, x + u, y + v, color); });
}

void draw_text_vertical(Image& image, int x, int y, std::string_view text, Rgb8 color, int scale) {
  scale = std::max(1, scale);
  const int bottom = y + text_width(text, scale) - 1;
  // Rotating counterclockwise: along the text goes up, down the glyphs goes right.
  for_each_pixel(text, scale, [&](int u, int v) { put_clipped(image, x + v, bottom - u, color); });
}

std::string truncate_text(std::string_view text, int max_length) {
  std::vector<std::size_t> starts;  // byte offset of each code point
  char32_t code_point = 0;
  for (std::size_t i = 0; i < text.size(); i += decode(text, i, code_point)) starts.push_back(i);
  const int length = static_cast<int>(starts.size());
  if (length <= max_length) return std::string(text);
  const std::string_view ellipsis = "...";
  const int keep = std::max(0, max_length - static_cast<int>(ellipsis.size()));
  if (keep == 0)
    return std::string(ellipsis.substr(0, static_cast<std::size_t>(std::max(0, max_length))));
  // Both ends stay: names that share a long start (paths, series of one family) remain distinct.
  const int head = keep / 2, tail = keep - head;
  const std::size_t head_end = starts[static_cast<std::size_t>(head)];
  const std::size_t tail_start = starts[static_cast<std::size_t>(length - tail)];
  return std::string(text.substr(0, head_end)) + std::string(ellipsis) +
         std::string(text.substr(tail_start));
}

}  // namespace vp

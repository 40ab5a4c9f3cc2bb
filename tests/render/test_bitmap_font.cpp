// The bitmap font: every printable glyph drawn and distinct, measured extents match what is drawn,
// UTF-8 drawn one glyph per code point, and drawing clipped to the image.
#include <gtest/gtest.h>

#include <bit>
#include <set>
#include <string>

#include "render/bitmap_font.h"

namespace vp {
namespace {

constexpr Rgb8 white{255, 255, 255}, ink{0, 0, 0};

struct Box {
  int x0 = 1 << 20, y0 = 1 << 20, x1 = -1, y1 = -1;  // inclusive; empty when x1 < x0
};

Box ink_box(const Image& image) {
  Box box;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (image.at(x, y) == white) continue;
      box.x0 = std::min(box.x0, x), box.x1 = std::max(box.x1, x);
      box.y0 = std::min(box.y0, y), box.y1 = std::max(box.y1, y);
    }
  }
  return box;
}

std::string printable(int c) {
  return std::string(1, static_cast<char>(c));
}

TEST(BitmapFont, EveryPrintableGlyphIsLitExceptSpaceAndAllAreDistinct) {
  std::set<std::array<std::uint8_t, glyph_height>> seen;
  for (char32_t c = 32; c <= 126; ++c) {
    const auto rows = glyph_rows(c);
    int lit = 0;
    for (auto row : rows) {
      EXPECT_EQ(row >> glyph_width, 0) << "glyph " << static_cast<int>(c) << " wider than 5";
      lit += std::popcount(static_cast<unsigned>(row));
    }
    if (c == ' ') {
      EXPECT_EQ(lit, 0);
    } else {
      EXPECT_GT(lit, 0) << "glyph " << static_cast<int>(c) << " is blank";
    }
    EXPECT_TRUE(seen.insert(rows).second) << "glyph " << static_cast<int>(c) << " repeats another";
  }
  // The replacement glyph is visible and unlike every real one.
  const auto replacement = glyph_rows(0xe9);
  EXPECT_FALSE(seen.count(replacement));
  EXPECT_EQ(glyph_rows(31), replacement);
  EXPECT_EQ(glyph_rows(127), replacement);
}

TEST(BitmapFont, TextWidthAndHeightAreTheExtentOfThePixelsDrawn) {
  // Each string starts with a glyph lit in its left column and ends with one lit in its right
  // column; H, M and W are also lit in the top and bottom rows.
  for (const std::string text : {"H", "HxH", "Mean 0.25 W", "M-|-W"}) {
    for (int scale : {1, 2, 3}) {
      Image image(260, 60);
      draw_text(image, 7, 11, text, ink, scale);
      const Box box = ink_box(image);
      EXPECT_EQ(box.x0, 7) << text;
      EXPECT_EQ(box.y0, 11) << text;
      EXPECT_EQ(box.x1 - box.x0 + 1, text_width(text, scale)) << text << " x" << scale;
      EXPECT_EQ(box.y1 - box.y0 + 1, text_height(scale)) << text << " x" << scale;
    }
  }
  // Every glyph stays inside its box, and the width grows by one advance per character.
  for (int c = 32; c <= 126; ++c) {
    Image image(40, 30);
    draw_text(image, 10, 10, printable(c) + printable(c), ink, 2);
    const Box box = ink_box(image);
    if (c == ' ') continue;
    EXPECT_GE(box.x0, 10);
    EXPECT_GE(box.y0, 10);
    EXPECT_LT(box.x1, 10 + text_width(printable(c) + printable(c), 2));
    EXPECT_LT(box.y1, 10 + text_height(2));
  }
  EXPECT_EQ(text_width(""), 0);
  EXPECT_EQ(text_width("ab") - text_width("a"), glyph_advance);
}

TEST(BitmapFont, VerticalTextIsTheHorizontalTextTurnedCounterclockwise) {
  const std::string text = "Cup #7";
  const int width = text_width(text, 2), height = text_height(2);
  Image across(width, height), up(height, width);
  draw_text(across, 0, 0, text, ink, 2);
  draw_text_vertical(up, 0, 0, text, ink, 2);
  int lit = 0;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      EXPECT_EQ(across.at(u, v), up.at(v, width - 1 - u));
      lit += across.at(u, v) == ink;
    }
  }
  EXPECT_GT(lit, 0);
}

TEST(BitmapFont, Utf8CodePointsDrawAsOneReplacementGlyphEach) {
  EXPECT_EQ(text_length("caf\xc3\xa9"), 4);               // é: two bytes, one glyph
  EXPECT_EQ(text_length("\xe6\x97\xa5\xe6\x9c\xac"), 2);  // two CJK characters
  EXPECT_EQ(text_length("\xf0\x9f\x99\x82!"), 2);         // a four-byte emoji
  EXPECT_EQ(text_length("a\x80z"), 3);                    // stray continuation byte
  EXPECT_EQ(text_length("a\xe6\x97"), 2);                 // cut-off sequence
  EXPECT_EQ(text_length("\xc1\x81"), 1);                  // overlong 'A'
  EXPECT_EQ(text_width("caf\xc3\xa9"), text_width("cafe"));
  // é, a control character and an overlong 'A' all draw the replacement glyph, unlike 'A' or '?'.
  auto drawn = [](const std::string& text) {
    Image image(12, 9);
    draw_text(image, 1, 1, text, ink);
    return image.rgb;
  };
  EXPECT_EQ(drawn("\xc3\xa9"), drawn("\x7f"));
  EXPECT_EQ(drawn("\xc1\x81"), drawn("\x7f"));
  EXPECT_NE(drawn("\xc3\xa9"), drawn("?"));
  EXPECT_NE(drawn("\xc1\x81"), drawn("A"));
}

TEST(BitmapFont, DrawingOverTheBorderIsClippedAndWritesNothingOutside) {
  // The small image must equal the matching window of a large one: a pixel written past a side
  // of the small image would wrap into another row of it and show up as a difference.
  const std::string text = "Wq|@\xc3\xa9~";
  const int margin = 40;
  for (int scale : {1, 3}) {
    for (int x : {-30, -7, -1, 0, 5, 14, 19, 25}) {
      for (int y : {-20, -3, 0, 4, 9, 12}) {
        for (bool vertical : {false, true}) {
          Image small(20, 10), large(20 + 2 * margin, 10 + 2 * margin);
          if (vertical) {
            draw_text_vertical(small, x, y, text, ink, scale);
            draw_text_vertical(large, x + margin, y + margin, text, ink, scale);
          } else {
            draw_text(small, x, y, text, ink, scale);
            draw_text(large, x + margin, y + margin, text, ink, scale);
          }
          ASSERT_EQ(small.rgb.size(), 20u * 10u * 3u);
          for (int row = 0; row < small.height; ++row) {
            for (int column = 0; column < small.width; ++column) {
              ASSERT_EQ(small.at(column, row), large.at(column + margin, row + margin))
                  << "at " << x << "," << y << " scale " << scale << " vertical " << vertical;
            }
          }
        }
      }
    }
  }
  Image empty(0, 0);
  draw_text(empty, 0, 0, "abc", ink);
  draw_text_vertical(empty, 0, 0, "abc", ink);
}

TEST(BitmapFont, TruncationKeepsBothEndsAndWholeCodePoints) {
  EXPECT_EQ(truncate_text("chair", 5), "chair");
  EXPECT_EQ(truncate_text("armchair", 6), "a...ir");
  EXPECT_EQ(truncate_text("/models/classic/cow.obj", 13), "/mode...w.obj");
  const std::string accented = "\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa8";  // é x5, è
  const std::string cut = truncate_text(accented, 5);
  EXPECT_EQ(cut, "\xc3\xa9...\xc3\xa8");
  EXPECT_EQ(text_length(cut), 5);
  for (int n = 0; n < 20; ++n) {
    const std::string name = "a long model name";
    const std::string t = truncate_text(name, n);
    EXPECT_EQ(text_length(t), std::min(n, text_length(name)));
    if (n >= 5 && t != name) {
      EXPECT_EQ(t.front(), name.front());
      EXPECT_EQ(t.back(), name.back());
      EXPECT_NE(t.find("..."), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace vp

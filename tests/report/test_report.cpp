#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "common/error.h"
#include "render/bitmap_font.h"
#include "render/color_map.h"
#include "render/png.h"
#include "report/dissimilarity_map.h"
#include "report/html_report.h"
#include "report/precision_recall_plot.h"

namespace vp {
namespace {

DistanceMatrix three_models() {
  return {{0, 1, 4}, {1, 0, 2}, {4, 2, 0}};
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

bool dark(Rgb8 c) {
  return c[0] < 100 && c[1] < 100 && c[2] < 100;
}

// Pixels of `image` in [x0, x1) x [y0, y1) that satisfy `test`.
template <class Test>
std::size_t pixels_in(const Image& image, int x0, int y0, int x1, int y1, Test test) {
  std::size_t n = 0;
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) n += test(image.at(x, y));
  }
  return n;
}

const std::vector<std::string> three_names{"cup", "fish", "vase"};

TEST(DissimilarityMap, ColoursRunFromBlueForSimilarToRedForDissimilar) {
  EXPECT_EQ(dissimilarity_color(0, 0, 4), map_color(ColorMap::rainbow, 0));
  EXPECT_EQ(dissimilarity_color(4, 0, 4), map_color(ColorMap::rainbow, 1));
  const Rgb8 low = dissimilarity_color(0, 0, 4), high = dissimilarity_color(4, 0, 4);
  EXPECT_GT(low[2], low[0]);    // blue
  EXPECT_GT(high[0], high[2]);  // red
  const DistanceMatrix d = three_models();
  const DissimilarityMapImage map = dissimilarity_map_image(three_names, d, "VMI", 20);
  ASSERT_EQ(map.cell, 20);
  ASSERT_GE(map.image.width, map.matrix_x + 3 * 20);
  ASSERT_GE(map.image.height, map.matrix_y + 3 * 20);
  EXPECT_EQ(map.image.at(map.matrix_x + 2, map.matrix_y + 2), low);    // diagonal cell (0, 0)
  EXPECT_EQ(map.image.at(map.matrix_x + 45, map.matrix_y + 2), high);  // row 0, column 2: max
  EXPECT_EQ(map.image.at(map.matrix_x + 2, map.matrix_y + 45), high);  // symmetric
  // Every pixel of every cell has its cell's colour: no label is drawn over the matrix.
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const Rgb8 c = dissimilarity_color(d[i][j], 0, 4);
      const int x = map.matrix_x + j * 20, y = map.matrix_y + i * 20;
      EXPECT_EQ(pixels_in(map.image, x, y, x + 20, y + 20, [&](Rgb8 p) { return p != c; }), 0u);
    }
  }
}

TEST(DissimilarityMap, ImageLabelsEachRowOnTheLeftAndEachColumnOnTop) {
  const DissimilarityMapImage map = dissimilarity_map_image(three_names, three_models(), "", 20);
  const Image& image = map.image;
  for (int k = 0; k < 3; ++k) {
    const int band = map.matrix_y + k * 20, column = map.matrix_x + k * 20;
    EXPECT_GT(pixels_in(image, 0, band, map.matrix_x, band + 20, dark), 5u) << "row " << k;
    EXPECT_GT(pixels_in(image, column, 0, column + 20, map.matrix_y, dark), 5u) << "column " << k;
  }
  // Nothing dark in the corner above the row labels and left of the column labels.
  EXPECT_EQ(pixels_in(image, 0, 0, map.matrix_x, map.matrix_y, dark), 0u);
  // A title adds dark pixels above the matrix, and only there.
  const DissimilarityMapImage titled =
      dissimilarity_map_image(three_names, three_models(), "Title", 20);
  ASSERT_EQ(titled.matrix_y, map.matrix_y);
  std::size_t differing = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < std::min(image.width, titled.image.width); ++x) {
      if (image.at(x, y) == titled.image.at(x, y)) continue;
      ++differing;
      EXPECT_LT(y, map.matrix_y - text_width("vase") - 1);
    }
  }
  EXPECT_GT(differing, 10u);
  // Cells too small for a line of text grow, so that every row keeps a label of its own.
  const DissimilarityMapImage small = dissimilarity_map_image(three_names, three_models(), "", 2);
  ASSERT_GE(small.cell, text_height());
  for (int k = 0; k < 3; ++k) {
    const int band = small.matrix_y + k * small.cell;
    EXPECT_GT(pixels_in(small.image, 0, band, small.matrix_x, band + small.cell, dark), 5u);
  }
}

TEST(DissimilarityMap, DifferentNamesDrawDifferentLabelsOnlyInTheirRowAndColumn) {
  const DissimilarityMapImage a =
      dissimilarity_map_image({"cup", "fish", "vase"}, three_models(), "VMI", 20);
  const DissimilarityMapImage b =
      dissimilarity_map_image({"cup", "bird", "vase"}, three_models(), "VMI", 20);
  ASSERT_EQ(a.image.width, b.image.width);
  ASSERT_EQ(a.image.height, b.image.height);
  ASSERT_EQ(a.matrix_x, b.matrix_x);
  std::size_t in_row = 0, in_column = 0;
  for (int y = 0; y < a.image.height; ++y) {
    for (int x = 0; x < a.image.width; ++x) {
      if (a.image.at(x, y) == b.image.at(x, y)) continue;
      const bool row = x < a.matrix_x && y >= a.matrix_y + 20 && y < a.matrix_y + 40;
      const bool column = y < a.matrix_y && x >= a.matrix_x + 20 && x < a.matrix_x + 40;
      EXPECT_TRUE(row || column) << "pixel " << x << "," << y << " changed";
      in_row += row, in_column += column;
    }
  }
  EXPECT_GT(in_row, 5u);
  EXPECT_GT(in_column, 5u);
}

TEST(DissimilarityMap, ImageTruncatesLongNamesAndShowsTheColourScale) {
  const std::string start(30, 'W'), end(30, 'M');
  const DissimilarityMapImage a =
      dissimilarity_map_image({start + "-one-" + end, "b", "c"}, three_models(), "", 20);
  const DissimilarityMapImage b = dissimilarity_map_image(
      {start + "-other-and-longer-" + end, "b", "c"}, three_models(), "", 20);
  EXPECT_EQ(a.image.rgb, b.image.rgb);  // both cut to the same 24 characters
  // Names alike up to their last characters stay distinguishable.
  const DissimilarityMapImage c =
      dissimilarity_map_image({start + "-one-" + end + "1", "b", "c"}, three_models(), "", 20);
  EXPECT_NE(a.image.rgb, c.image.rgb);
  EXPECT_LE(a.matrix_x, text_width(std::string(max_label_length, 'W')) + 20);
  // The colour scale right of the matrix: red at its top, blue at its bottom; values around it.
  const int right = a.matrix_x + 3 * 20;
  bool scale_found = false;
  for (int x = right; x < a.image.width && !scale_found; ++x) {
    const Rgb8 top = a.image.at(x, a.matrix_y), bottom = a.image.at(x, a.matrix_y + 3 * 20 - 1);
    scale_found = top[0] > 200 && top[2] < 80 && bottom[2] > 150 && bottom[0] < 80;
  }
  EXPECT_TRUE(scale_found);
  EXPECT_GT(pixels_in(a.image, right, 0, a.image.width, a.matrix_y, dark), 5u);  // "4"
  EXPECT_GT(pixels_in(a.image, right, a.matrix_y + 3 * 20, a.image.width, a.image.height, dark),
            5u);  // "0"
  EXPECT_THROW(dissimilarity_map_image({"a", "b"}, three_models(), ""), Error);
  EXPECT_THROW(dissimilarity_map_image({}, {}, ""), Error);
}

TEST(DissimilarityMap, SvgLabelsRowsAndColumnsAndEscapesNames) {
  const std::vector<std::string> names{"cup <1>", "cup & saucer", "fish"};
  const std::string svg = dissimilarity_map_svg(names, three_models(), "VMI");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(count(svg, "<title>"), 9u);  // one per cell
  // Row and column labels, and the titles of row 0 (3) and column 0 (3).
  EXPECT_EQ(count(svg, "cup &lt;1&gt;"), 2u + 6u);
  EXPECT_EQ(svg.find("cup <1>"), std::string::npos);
  EXPECT_NE(svg.find("cup &amp; saucer"), std::string::npos);
}

TEST(DissimilarityMap, CsvHasAHeaderAndOneRowPerModel) {
  const std::string csv = dissimilarity_csv({"a", "b,c", "d\"e"}, three_models());
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "model,a,\"b,c\",\"d\"\"e\"");
  std::getline(lines, line);
  EXPECT_EQ(line, "a,0,1,4");
  std::getline(lines, line);
  EXPECT_EQ(line, "\"b,c\",1,0,2");
  EXPECT_THROW(dissimilarity_csv({"a"}, three_models()), Error);
}

TEST(HtmlReport, Base64MatchesRfc4648Vectors) {
  auto encode = [](const std::string& s) {
    return base64_encode({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()});
  };
  EXPECT_EQ(encode(""), "");
  EXPECT_EQ(encode("f"), "Zg==");
  EXPECT_EQ(encode("fo"), "Zm8=");
  EXPECT_EQ(encode("foo"), "Zm9v");
  EXPECT_EQ(encode("foobar"), "Zm9vYmFy");
}

TEST(HtmlReport, EmbedsThreeMapsAndListsNearestFirst) {
  const auto png = encode_png(Image(4, 4, {10, 20, 30}));
  const std::vector<ReportModel> models{{"a", png}, {"b", png}, {"c", {}}};
  const std::string html =
      similarity_report_html(models, {three_models(), three_models(), three_models()}, 10);
  EXPECT_EQ(count(html, "<svg"), 3u);
  EXPECT_EQ(count(html, "data:image/png;base64," + base64_encode(png)),
            2u + 4u);                                                     // headers + lists
  EXPECT_EQ(html.find("http"), html.find("http://www.w3.org/2000/svg"));  // nothing fetched
  // Row of model c: its nearest is b (2), then a (4).
  const auto row_c = html.rfind("<tr>");
  const auto b_at = html.find(">b<", row_c), a_at = html.find(">a<", row_c);
  ASSERT_NE(b_at, std::string::npos);
  ASSERT_NE(a_at, std::string::npos);
  EXPECT_LT(b_at, a_at);
}

TEST(PrecisionRecallPlot, DrawsEachSeriesInItsColour) {
  const Rgb8 red{220, 40, 40};
  const std::vector<PrecisionRecallSeries> series{{{{0.5, 1.0}, {1.0, 0.5}}, red}};
  const Image plot = precision_recall_plot(series, 200);
  EXPECT_GT(pixels_in(plot, 0, 0, plot.width, plot.height, [&](Rgb8 c) { return c == red; }), 50u);
  EXPECT_THROW(precision_recall_plot(series, 10), Error);
}

TEST(PrecisionRecallPlot, LegendNamesEachNamedSeriesInItsColour) {
  // Series without points draw no curve, so any pixel of their colour is the legend's.
  const Rgb8 blue{40, 90, 220}, green{30, 160, 60}, red{220, 40, 40};
  auto plot = [&](const std::string& second_name) {
    const std::vector<PrecisionRecallSeries> series{
        {{}, blue, "VMI"}, {{}, green, second_name}, {{}, red, ""}};
    return precision_recall_plot(series, 480);
  };
  const Image named = plot("saliency");
  auto count = [&](const Image& image, Rgb8 colour) {
    return pixels_in(image, 0, 0, image.width, image.height, [&](Rgb8 c) { return c == colour; });
  };
  EXPECT_GT(count(named, blue), 20u);
  EXPECT_GT(count(named, green), 20u);
  EXPECT_EQ(count(named, red), 0u);  // unnamed: no legend entry
  EXPECT_NE(named.rgb, plot("combined").rgb);
}

TEST(PrecisionRecallPlot, AxesCarryTickValuesAndTheirNames) {
  const Image plot = precision_recall_plot({}, 300);
  // The axes are the black lines; find the x axis (lowest long black row) and the y axis.
  const Rgb8 black{0, 0, 0};
  int axis_y = -1, axis_x = plot.width;
  for (int y = 0; y < plot.height; ++y) {
    if (pixels_in(plot, 0, y, plot.width, y + 1, [&](Rgb8 c) { return c == black; }) > 150u)
      axis_y = y;
  }
  for (int x = plot.width - 1; x >= 0; --x) {
    if (pixels_in(plot, x, 0, x + 1, plot.height, [&](Rgb8 c) { return c == black; }) > 150u)
      axis_x = x;
  }
  ASSERT_GT(axis_y, plot.height / 2);
  ASSERT_LT(axis_x, plot.width / 2);
  auto ink = [&](Rgb8 c) { return dark(c) && c != black; };
  // Below the x axis: tick values and "recall"; left of the y axis: tick values and "precision".
  const std::size_t below = pixels_in(plot, axis_x, axis_y + 2, plot.width, plot.height, ink);
  const std::size_t left = pixels_in(plot, 0, 0, axis_x - 1, axis_y, ink);
  EXPECT_GT(below, 100u);
  EXPECT_GT(left, 100u);
  // A tick value under each fifth of the x axis and left of each fifth of the y axis.
  int axis_right = axis_x, axis_top = axis_y;
  while (axis_right + 1 < plot.width && plot.at(axis_right + 1, axis_y) == black) ++axis_right;
  while (axis_top > 0 && plot.at(axis_x, axis_top - 1) == black) --axis_top;
  const int band = text_height() + 8;
  for (int k = 0; k <= 5; ++k) {
    const int x = axis_x + k * (axis_right - axis_x) / 5, y = axis_y - k * (axis_y - axis_top) / 5;
    EXPECT_GT(pixels_in(plot, x - 3, axis_y + 2, x + 4, axis_y + band, ink), 0u) << "x tick " << k;
    EXPECT_GT(pixels_in(plot, axis_x - 30, y - 3, axis_x - 1, y + 4, ink), 0u) << "y tick " << k;
  }
}

}  // namespace
}  // namespace vp

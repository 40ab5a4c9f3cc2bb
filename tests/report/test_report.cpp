#include <gtest/gtest.h>

#include <sstream>

#include "common/error.h"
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

TEST(DissimilarityMap, ColoursRunFromBlueForSimilarToRedForDissimilar) {
  EXPECT_EQ(dissimilarity_color(0, 0, 4), map_color(ColorMap::rainbow, 0));
  EXPECT_EQ(dissimilarity_color(4, 0, 4), map_color(ColorMap::rainbow, 1));
  const Rgb8 low = dissimilarity_color(0, 0, 4), high = dissimilarity_color(4, 0, 4);
  EXPECT_GT(low[2], low[0]);    // blue
  EXPECT_GT(high[0], high[2]);  // red
  const Image image = dissimilarity_map_image(three_models(), 5);
  ASSERT_EQ(image.width, 15);
  EXPECT_EQ(image.at(2, 2), low);    // diagonal cell (0, 0)
  EXPECT_EQ(image.at(12, 2), high);  // cell (row 0, column 2), the largest value
  EXPECT_EQ(image.at(2, 12), high);  // symmetric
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
  std::size_t red_pixels = 0;
  for (int y = 0; y < plot.height; ++y) {
    for (int x = 0; x < plot.width; ++x) red_pixels += plot.at(x, y) == red;
  }
  EXPECT_GT(red_pixels, 50u);
  EXPECT_THROW(precision_recall_plot(series, 10), Error);
}

}  // namespace
}  // namespace vp

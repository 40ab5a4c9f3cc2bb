#include "report/precision_recall_plot.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace vp {

namespace {

// A line of thickness ~2 by dense sampling (plots are small; no need for Bresenham).
void draw_line(Image& image, double x0, double y0, double x1, double y1, Rgb8 color) {
  const int steps = static_cast<int>(std::max(std::abs(x1 - x0), std::abs(y1 - y0)) * 2) + 1;
  for (int s = 0; s <= steps; ++s) {
    const double t = static_cast<double>(s) / steps;
    const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
    const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
    for (int dy = 0; dy <= 1; ++dy) {
      for (int dx = 0; dx <= 1; ++dx) {
        if (x + dx >= 0 && x + dx < image.width && y + dy >= 0 && y + dy < image.height) {
          image.set(x + dx, y + dy, color);
        }
      }
    }
  }
}

}  // namespace

Image precision_recall_plot(std::span<const PrecisionRecallSeries> series, int size) {
  if (size < 64) throw Error(ErrorCode::invalid_argument, "plot size must be at least 64 pixels");
  Image image(size, size);
  const double margin = size * 0.08, extent = size - 2 * margin;
  auto px = [&](double recall) { return margin + recall * extent; };
  auto py = [&](double precision) { return size - margin - precision * extent; };
  for (int k = 0; k <= 10; ++k) {
    const double t = k / 10.0;
    const Rgb8 grid = k == 0 ? Rgb8{0, 0, 0} : Rgb8{225, 225, 225};
    draw_line(image, px(t), py(0), px(t), py(1), grid);
    draw_line(image, px(0), py(t), px(1), py(t), grid);
  }
  draw_line(image, px(0), py(0), px(1), py(0), {0, 0, 0});
  draw_line(image, px(0), py(0), px(0), py(1), {0, 0, 0});
  for (const auto& s : series) {
    for (std::size_t i = 1; i < s.points.size(); ++i) {
      draw_line(image, px(s.points[i - 1].recall), py(s.points[i - 1].precision),
                px(s.points[i].recall), py(s.points[i].precision), s.color);
    }
  }
  return image;
}

}  // namespace vp

#include "report/precision_recall_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/error.h"
#include "render/bitmap_font.h"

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
  const int scale = size >= 400 ? 2 : 1, line = text_height(scale), pad = 4 * scale;
  const int gap = 3 * scale, sample = 16 * scale;
  const Rgb8 ink{25, 25, 25};

  // Legend entries (a stroke in the series' colour, then its name), wrapped into rows.
  struct Entry {
    int x, y;
    const PrecisionRecallSeries* series;
  };
  std::vector<Entry> legend;
  int entry_x = pad, row = 0;
  for (const auto& s : series) {
    if (s.name.empty()) continue;
    const int entry_width = sample + gap + text_width(s.name, scale);
    if (entry_x > pad && entry_x + entry_width > size - pad) entry_x = pad, ++row;
    legend.push_back({entry_x, pad + row * (line + gap), &s});
    entry_x += entry_width + 4 * gap;
  }
  const int legend_height = legend.empty() ? 0 : (row + 1) * (line + gap);

  auto tick = [](int k) {
    char text[8];
    std::snprintf(text, sizeof text, "%.1f", k / 5.0);
    return std::string(text);
  };
  const double top = 2 * pad + legend_height;
  const double left = pad + line + gap + text_width(tick(0), scale) + gap;
  // The x tick values sit half a line lower than the y axis's lowest one reaches, clear of it.
  const int tick_y = line / 2 + gap;
  const double bottom = tick_y + line + gap + line + pad, right = pad + text_width(tick(5), scale);
  const double extent_x = size - left - right, extent_y = size - top - bottom;
  if (extent_y < 16) throw Error(ErrorCode::invalid_argument, "plot: too many series to name");
  auto px = [&](double recall) { return left + recall * extent_x; };
  auto py = [&](double precision) { return size - bottom - precision * extent_y; };

  for (int k = 0; k <= 10; ++k) {
    const double t = k / 10.0;
    const Rgb8 grid = k == 0 ? Rgb8{0, 0, 0} : Rgb8{225, 225, 225};
    draw_line(image, px(t), py(0), px(t), py(1), grid);
    draw_line(image, px(0), py(t), px(1), py(t), grid);
  }
  draw_line(image, px(0), py(0), px(1), py(0), {0, 0, 0});
  draw_line(image, px(0), py(0), px(0), py(1), {0, 0, 0});
  for (int k = 0; k <= 5; ++k) {
    const std::string text = tick(k);
    const int width = text_width(text, scale);
    const int x = static_cast<int>(std::lround(px(k / 5.0))) - width / 2;
    draw_text(image, x, static_cast<int>(std::lround(py(0))) + tick_y, text, ink, scale);
    const int y = static_cast<int>(std::lround(py(k / 5.0))) - line / 2;
    draw_text(image, static_cast<int>(left) - gap - width, y, text, ink, scale);
  }
  const int recall_width = text_width("recall", scale),
            precision_width = text_width("precision", scale);
  draw_text(image, static_cast<int>(px(0.5)) - recall_width / 2, size - pad - line, "recall", ink,
            scale);
  draw_text_vertical(image, pad, static_cast<int>(py(0.5)) - precision_width / 2, "precision", ink,
                     scale);

  for (const auto& s : series) {
    for (std::size_t i = 1; i < s.points.size(); ++i) {
      draw_line(image, px(s.points[i - 1].recall), py(s.points[i - 1].precision),
                px(s.points[i].recall), py(s.points[i].precision), s.color);
    }
  }
  for (const Entry& e : legend) {
    for (int k = 0; k < scale; ++k) {
      const double y = e.y + line / 2 - 1 + 2 * k;
      draw_line(image, e.x, y, e.x + sample, y, e.series->color);
    }
    draw_text(image, e.x + sample + gap, e.y, e.series->name, ink, scale);
  }
  return image;
}

}  // namespace vp

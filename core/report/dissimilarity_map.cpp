#include "report/dissimilarity_map.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string_view>

#include "common/error.h"
#include "render/bitmap_font.h"
#include "render/color_map.h"
#include "report/model_labels.h"

namespace vp {

namespace {

void check_square(const std::vector<std::string>* names, const DistanceMatrix& d) {
  for (const auto& row : d) {
    if (row.size() != d.size())
      throw Error(ErrorCode::invalid_argument, "map: matrix must be square");
  }
  if (names && names->size() != d.size()) {
    throw Error(ErrorCode::invalid_argument, "map: one name per row is needed");
  }
}

std::pair<double, double> value_range(const DistanceMatrix& d) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const auto& row : d) {
    for (double v : row) low = std::min(low, v), high = std::max(high, v);
  }
  if (!(low <= high)) return {0, 1};
  return {low, high};
}

std::string hex(Rgb8 c) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buffer;
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

/// A text cell of a CSV file. One that a spreadsheet would read as a formula (starting with = + -
/// @, tab or carriage return: OWASP's CSV injection rule) is prefixed with a single quote and
/// quoted, so a model named "=HYPERLINK(...)" stays text.
std::string csv_field(const std::string& text) {
  const bool formula =
      !text.empty() && std::string_view("=+-@\t\r").find(text[0]) != std::string_view::npos;
  if (!formula && text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = formula ? "\"'" : "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

}  // namespace

Rgb8 dissimilarity_color(double value, double low, double high) {
  const double t = high > low ? (value - low) / (high - low) : 0.0;
  return map_color(ColorMap::rainbow, t);
}

std::string escape_xml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

DissimilarityMapImage dissimilarity_map_image(const std::vector<std::string>& names,
                                              const DistanceMatrix& d, const std::string& title,
                                              int cell) {
  check_square(&names, d);
  if (d.empty() || cell < 1) throw Error(ErrorCode::invalid_argument, "map: nothing to draw");
  const auto [low, high] = value_range(d);
  const int n = static_cast<int>(d.size());
  // Text grows with the cells (up to 3x) so that a map of few models stays readable.
  const int scale = std::clamp(cell / 16, 1, 3), line = text_height(scale);
  cell = std::max(cell, line + 2);
  const int pad = 4 * scale, gap = 3 * scale;
  std::vector<std::string> labels = model_labels(names);
  int label_extent = 0;
  for (auto& label : labels) {
    label = truncate_text(label, max_label_length);
    label_extent = std::max(label_extent, text_width(label, scale));
  }
  const std::string high_text = number(high), low_text = number(low);

  DissimilarityMapImage map;
  map.cell = cell;
  map.matrix_x = pad + label_extent + gap;
  map.matrix_y = pad + line + pad + label_extent + gap;
  const int size = n * cell, bar_x = map.matrix_x + size + 4 * gap, bar_width = 12 * scale;
  const int bar_height = std::max(size, 64);
  const int width = std::max(
      bar_x + std::max({bar_width, text_width(high_text, scale), text_width(low_text, scale)}),
      map.matrix_x + text_width(title, scale));
  map.image = Image(width + pad, map.matrix_y + bar_height + gap + line + pad);
  Image& image = map.image;

  const Rgb8 ink{25, 25, 25};
  draw_text(image, map.matrix_x, pad, title, ink, scale);
  for (int i = 0; i < n; ++i) {
    const std::string& label = labels[static_cast<std::size_t>(i)];
    const int along = text_width(label, scale), centre = (cell - line) / 2;
    draw_text(image, map.matrix_x - gap - along, map.matrix_y + i * cell + centre, label, ink,
              scale);
    draw_text_vertical(image, map.matrix_x + i * cell + centre, map.matrix_y - gap - along, label,
                       ink, scale);
    for (int j = 0; j < n; ++j) {
      const Rgb8 c = dissimilarity_color(
          d[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)], low, high);
      for (int y = 0; y < cell; ++y) {
        for (int x = 0; x < cell; ++x)
          image.set(map.matrix_x + j * cell + x, map.matrix_y + i * cell + y, c);
      }
    }
  }
  // Colour scale: blue (similar, low) at the bottom, red (dissimilar, high) at the top.
  for (int y = 0; y < bar_height; ++y) {
    const Rgb8 c = map_color(ColorMap::rainbow, 1.0 - (y + 0.5) / bar_height);
    for (int x = 0; x < bar_width; ++x) image.set(bar_x + x, map.matrix_y + y, c);
  }
  draw_text(image, bar_x, map.matrix_y - gap - line, high_text, ink, scale);
  draw_text(image, bar_x, map.matrix_y + bar_height + gap, low_text, ink, scale);
  return map;
}

std::string dissimilarity_map_svg(const std::vector<std::string>& names, const DistanceMatrix& d,
                                  const std::string& title) {
  check_square(&names, d);
  const auto [low, high] = value_range(d);
  const int n = static_cast<int>(d.size());
  const std::vector<std::string> labels = model_labels(names);  // full names in the cell titles
  std::size_t longest = 1;
  for (const auto& label : labels) longest = std::max(longest, label.size());
  const int cell = 18, label = static_cast<int>(std::min<std::size_t>(longest, 40) * 7 + 10);
  const int top = label + 30, left = label, scale_width = 16;
  const int width = left + n * cell + 60 + scale_width, height = top + n * cell + 20;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  svg << "<text x=\"" << left << "\" y=\"16\" font-size=\"14\">" << escape_xml(title)
      << "</text>\n";
  for (int j = 0; j < n; ++j) {
    const int x = left + j * cell + cell / 2 + 4, y = top - 6;
    svg << "<text transform=\"translate(" << x << "," << y << ") rotate(-90)\">"
        << escape_xml(labels[static_cast<std::size_t>(j)]) << "</text>\n";
  }
  for (int i = 0; i < n; ++i) {
    svg << "<text x=\"" << left - 6 << "\" y=\"" << top + i * cell + cell - 5
        << "\" text-anchor=\"end\">" << escape_xml(labels[static_cast<std::size_t>(i)])
        << "</text>\n";
    for (int j = 0; j < n; ++j) {
      const double v = d[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
      svg << "<rect x=\"" << left + j * cell << "\" y=\"" << top + i * cell << "\" width=\"" << cell
          << "\" height=\"" << cell << "\" fill=\"" << hex(dissimilarity_color(v, low, high))
          << "\"><title>" << escape_xml(names[static_cast<std::size_t>(i)]) << " / "
          << escape_xml(names[static_cast<std::size_t>(j)]) << ": " << number(v)
          << "</title></rect>\n";
    }
  }
  // Colour scale: blue (similar, low) at the bottom, red (dissimilar, high) at the top.
  const int scale_x = left + n * cell + 20, steps = 32, scale_height = std::max(n * cell, 64);
  for (int k = 0; k < steps; ++k) {
    const double t = 1.0 - (k + 0.5) / steps;
    svg << "<rect x=\"" << scale_x << "\" y=\"" << top + k * scale_height / steps << "\" width=\""
        << scale_width << "\" height=\"" << scale_height / steps + 1 << "\" fill=\""
        << hex(map_color(ColorMap::rainbow, t)) << "\"/>\n";
  }
  svg << "<text x=\"" << scale_x << "\" y=\"" << top - 4 << "\">" << number(high) << "</text>\n";
  svg << "<text x=\"" << scale_x << "\" y=\"" << top + scale_height + 12 << "\">" << number(low)
      << "</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

std::string dissimilarity_csv(const std::vector<std::string>& names, const DistanceMatrix& d) {
  check_square(&names, d);
  std::ostringstream csv;
  csv << "model";
  for (const auto& name : names) csv << "," << csv_field(name);
  csv << "\n";
  for (std::size_t i = 0; i < d.size(); ++i) {
    csv << csv_field(names[i]);
    for (double v : d[i]) csv << "," << number(v);
    csv << "\n";
  }
  return csv.str();
}

}  // namespace vp

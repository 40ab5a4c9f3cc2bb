#include "report/html_report.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <sstream>

#include "common/error.h"

namespace vp {

namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

std::string thumbnail(const ReportModel& model, int size) {
  if (model.thumbnail_png.empty()) {
    return "<div class=\"none\" style=\"width:" + std::to_string(size) +
           "px;height:" + std::to_string(size) + "px\"></div>";
  }
  return "<img width=\"" + std::to_string(size) + "\" height=\"" + std::to_string(size) +
         "\" alt=\"" + escape_xml(model.name) + "\" src=\"data:image/png;base64," +
         base64_encode(model.thumbnail_png) + "\">";
}

}  // namespace

std::string base64_encode(std::span<const std::uint8_t> bytes) {
  static constexpr char alphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t a = bytes[i];
    const std::uint32_t b = i + 1 < bytes.size() ? bytes[i + 1] : 0;
    const std::uint32_t c = i + 2 < bytes.size() ? bytes[i + 2] : 0;
    const std::uint32_t triple = (a << 16) | (b << 8) | c;
    out += alphabet[(triple >> 18) & 63];
    out += alphabet[(triple >> 12) & 63];
    out += i + 1 < bytes.size() ? alphabet[(triple >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? alphabet[triple & 63] : '=';
  }
  return out;
}

std::string similarity_report_html(std::span<const ReportModel> models, const ReportMatrices& m,
                                   std::size_t nearest) {
  const std::size_t n = models.size();
  if (m.d.size() != n || m.d_vmi.size() != n || m.d_saliency.size() != n) {
    throw Error(ErrorCode::invalid_argument, "report: one matrix row per model is needed");
  }
  std::vector<std::string> names;
  for (const auto& model : models) names.push_back(model.name);
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
          "<title>Shape similarity</title>\n<style>body{font-family:sans-serif;margin:24px}"
          "table{border-collapse:collapse}td{padding:2px 4px;text-align:center;font-size:11px;"
          "vertical-align:top}.none{background:#eee}.maps{display:flex;flex-wrap:wrap;gap:24px}"
          "th{text-align:left;padding-right:12px}</style></head><body>\n"
          "<h1>Shape similarity</h1>\n<p>Dissimilarity by spherical registration of VMI and "
          "saliency "
          "spheres: blue is similar, red dissimilar.</p>\n<div class=\"maps\">\n";
  html << "<div>" << dissimilarity_map_svg(names, m.d_vmi, "VMI spheres") << "</div>\n";
  html << "<div>" << dissimilarity_map_svg(names, m.d_saliency, "Saliency spheres") << "</div>\n";
  html << "<div>" << dissimilarity_map_svg(names, m.d, "Combined (VMI and saliency)") << "</div>\n";
  html << "</div>\n<h2>Nearest models (combined)</h2>\n<table>\n";
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::size_t> order;
    for (std::size_t j = 0; j < n; ++j) {
      if (j != i) order.push_back(j);
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return m.d[i][a] < m.d[i][b]; });
    order.resize(std::min(order.size(), nearest));
    html << "<tr><th>" << thumbnail(models[i], 96) << "<br>" << escape_xml(models[i].name)
         << "</th>";
    for (auto j : order) {
      html << "<td>" << thumbnail(models[j], 72) << "<br>" << escape_xml(models[j].name) << "<br>"
           << number(m.d[i][j]) << "</td>";
    }
    html << "</tr>\n";
  }
  html << "</table>\n</body></html>\n";
  return html.str();
}

}  // namespace vp

#pragma once
// The similarity report as one self-contained HTML file: the three dissimilarity maps (VMI,
// saliency, combined; thesis figs. 7.4, 7.6, 7.8) and, for each model, its ten nearest by the
// combined dissimilarity with thumbnails (fig. 7.5, 7.9), pictures embedded as PNG data URIs.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "report/dissimilarity_map.h"

namespace vp {

struct ReportModel {
  std::string name;
  std::vector<std::uint8_t> thumbnail_png;  ///< PNG bytes, or empty for no picture
};

struct ReportMatrices {
  DistanceMatrix d, d_vmi, d_saliency;
};

/// The HTML document; `nearest` results per model (the model itself excluded).
std::string similarity_report_html(std::span<const ReportModel> models,
                                   const ReportMatrices& matrices, std::size_t nearest = 10);

/// Standard base64 (RFC 4648) of bytes, for data URIs.
std::string base64_encode(std::span<const std::uint8_t> bytes);

}  // namespace vp

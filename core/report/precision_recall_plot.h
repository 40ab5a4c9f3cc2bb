#pragma once
// A precision-recall plot as an image: recall on x, precision on y, both 0..1 with a grid every
// 0.1 and labelled ticks every 0.2, one coloured curve per descriptor and a legend naming them.
#include <span>
#include <string>
#include <vector>

#include "render/image.h"
#include "similarity/retrieval_metrics.h"

namespace vp {

struct PrecisionRecallSeries {
  std::vector<PrecisionRecallPoint> points;
  Rgb8 color;
  std::string name = {};  ///< its legend entry; unnamed series have none
};

/// The plot, `size` x `size` pixels; the legend sits above the axes, wrapped to the width.
Image precision_recall_plot(std::span<const PrecisionRecallSeries> series, int size = 480);

}  // namespace vp

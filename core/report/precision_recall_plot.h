#pragma once
// A precision-recall plot as an image: recall on x, precision on y, both 0..1 with a grid every
// 0.1, one coloured curve per descriptor.
#include <span>
#include <vector>

#include "render/image.h"
#include "similarity/retrieval_metrics.h"

namespace vp {

struct PrecisionRecallSeries {
  std::vector<PrecisionRecallPoint> points;
  Rgb8 color;
};

/// The plot, `size` x `size` pixels.
Image precision_recall_plot(std::span<const PrecisionRecallSeries> series, int size = 480);

}  // namespace vp

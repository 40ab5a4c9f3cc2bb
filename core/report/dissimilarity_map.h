#pragma once
// The dissimilarity map of thesis figs. 7.4, 7.6 and 7.8: a matrix of models, each cell coloured
// from blue (similar) to red (dissimilar) over the matrix's range, with labelled rows and columns;
// as an image, an SVG document and CSV text.
#include <string>
#include <vector>

#include "render/image.h"

namespace vp {

using DistanceMatrix = std::vector<std::vector<double>>;

/// Colour of a dissimilarity in [low, high]: blue -> cyan -> green -> yellow -> red.
Rgb8 dissimilarity_color(double value, double low, double high);

/// The map as a raster, with where its matrix lies in it.
struct DissimilarityMapImage {
  Image image;
  int matrix_x = 0;  ///< left edge of cell (0, 0)
  int matrix_y = 0;  ///< top edge of cell (0, 0)
  int cell = 0;      ///< pixels per model, each way
};

/// The map as a raster, like the SVG: the title on top, column labels above the matrix (rotated,
/// reading upwards), row labels on its left, and a colour scale with its low and high values on
/// its right. Names longer than `max_label_length` characters are shortened with "..." in their
/// middle. Cells are `cell` pixels, or as many as a line of label text needs so that labels never
/// overlap.
DissimilarityMapImage dissimilarity_map_image(const std::vector<std::string>& names,
                                              const DistanceMatrix& d, const std::string& title,
                                              int cell = 16);

inline constexpr int max_label_length = 24;

/// The map as a standalone SVG document: title, column labels on top, row labels on the left, one
/// cell per pair with its value as a tooltip, and a colour scale.
std::string dissimilarity_map_svg(const std::vector<std::string>& names, const DistanceMatrix& d,
                                  const std::string& title);

/// CSV: a header row ("", names...), then one row per model (name, values...).
std::string dissimilarity_csv(const std::vector<std::string>& names, const DistanceMatrix& d);

/// Text escaped for XML/HTML content and attributes.
std::string escape_xml(const std::string& text);

}  // namespace vp

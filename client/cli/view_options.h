#pragma once
// Options shared by the selection, saliency, occlusion and picture subcommands.
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "arguments.h"
#include "mesh/adjacency.h"
#include "render/up_axis.h"
#include "selection/best_views.h"

namespace vp::cli {

enum class Neighbourhood { edge, vertex };

/// --neighbours edge|vertex: the triangle neighbourhood of mesh saliency (5.6), edge by default.
inline Neighbourhood saliency_neighbourhood(const Arguments& args) {
  const std::string kind = args.value_or("neighbours", "edge");
  if (kind == "edge") return Neighbourhood::edge;
  if (kind == "vertex") return Neighbourhood::vertex;
  throw UsageError("--neighbours must be edge or vertex, got '" + kind + "'");
}

inline std::vector<std::vector<std::uint32_t>> saliency_neighbours(Neighbourhood kind,
                                                                   const Mesh& mesh) {
  return kind == Neighbourhood::edge ? edge_adjacent_triangles(mesh) : vertex_ring_triangles(mesh);
}

/// --count N and --ratio R of the best-view selection (4.1): 6 views by default; a ratio alone
/// selects until the VMI-ratio falls below it.
inline BestViewSettings best_view_settings(const Arguments& args, std::size_t viewpoint_count) {
  BestViewSettings settings;
  const bool ratio_only = args.has("ratio") && !args.has("count");
  settings.max_views = ratio_only ? viewpoint_count
                                  : static_cast<std::size_t>(args.integer_or(
                                        "count", 6, 1, static_cast<long>(viewpoint_count)));
  settings.ratio_threshold = args.number_or("ratio", 0.0, 0.0, 1.0);
  return settings;
}

inline std::vector<std::uint32_t> selected_ids(const BestViewSelection& selection) {
  std::vector<std::uint32_t> ids;
  for (const auto& view : selection.views) ids.push_back(view.id);
  return ids;
}

/// --up-axis +X|-X|+Y|-Y|+Z|-Z: what points up in pictures; by default the convention of the mesh's
/// `format` (format_up_axis: STL +Z, the others +Y).
inline UpAxis picture_up_axis(const Arguments& args, const std::string& format) {
  const auto text = args.value("up-axis");
  if (!text) return format_up_axis(format);
  const auto axis = parse_up_axis(*text);
  if (!axis)
    throw UsageError(std::string("--up-axis must be ") + up_axis_choices + ", got '" + *text + "'");
  return *axis;
}

/// --name WxH for a picture size, within 8..8192 per side.
inline std::pair<int, int> picture_size(const Arguments& args, const std::string& name, int width,
                                        int height) {
  const auto text = args.value(name);
  if (!text) return {width, height};
  int w = 0, h = 0;
  char tail = 0;
  if (std::sscanf(text->c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 8 || h < 8 || w > 8192 ||
      h > 8192) {
    throw UsageError("--" + name + " must look like 640x480 (8..8192 per side), got '" + *text +
                     "'");
  }
  return {w, h};
}

}  // namespace vp::cli

#include "pipeline/ingest.h"

#include "channel/channel_analysis.h"
#include "channel/reversed_channel.h"
#include "common/error.h"
#include "occlusion/information_ambient_occlusion.h"
#include "render/png.h"
#include "render/render_view.h"
#include "selection/best_views.h"
#include "selection/tours.h"
#include "similarity/compute_descriptor.h"
#include "visibility/camera.h"
#include "visibility/embree_scene.h"

namespace vp {
namespace {

void report(const IngestProgress& progress, double fraction) {
  if (progress) progress(fraction);
}

MeshSummary summarize(const LoadedMesh& loaded, const Mesh& normalized,
                      const BoundingSphere& original) {
  MeshSummary summary;
  summary.format = loaded.format;
  summary.triangles = normalized.triangles.size();
  summary.vertices = normalized.vertices.size();
  summary.input_triangles = loaded.input_triangles;
  summary.degenerate_dropped = loaded.degenerate_dropped;
  summary.area = surface_area(normalized);
  summary.original_sphere = original;
  return summary;
}

std::vector<BestView> best_views_of(const ChannelAnalysis& analysis,
                                    const IngestSettings& settings) {
  BestViewSettings selection;
  selection.max_views = static_cast<std::size_t>(settings.best_view_count);
  selection.ratio_threshold = settings.best_view_ratio;
  std::vector<BestView> views;
  for (const SelectedView& view : select_best_views(analysis.channel, selection).views) {
    views.push_back({view.id, analysis.sphere.positions[view.id], view.vmi_merged, view.ratio});
  }
  return views;
}

}  // namespace

std::optional<BestView> picture_view(std::span<const BestView> views, UpAxis up) {
  if (views.empty()) return std::nullopt;
  // Below about 20 degrees under the horizon a person sees the underside rather than the shape.
  constexpr double lowest_elevation_sine = -0.34;
  const Vec3 u = up_vector(up);
  for (const BestView& view : views) {
    if (dot(normalized(view.position), u) >= lowest_elevation_sine) return view;
  }
  return views.front();
}

std::vector<std::uint8_t> render_thumbnail(const Mesh& normalized_mesh,
                                           std::span<const BestView> views, UpAxis up, int size) {
  const auto view = picture_view(views, up);
  if (!view) return {};
  const EmbreeScene scene(normalized_mesh);
  const Camera camera = make_viewpoint_camera(view->position, size, size, 1.0, up_vector(up));
  return encode_png(render_view(normalized_mesh, scene, camera));
}

std::vector<std::uint8_t> render_thumbnail_of_file(std::span<const std::byte> bytes,
                                                   std::string_view format, const LoadOptions& load,
                                                   std::span<const BestView> views, UpAxis up,
                                                   int size) {
  const LoadedMesh loaded = load_mesh_memory(bytes, format, load);
  return render_thumbnail(normalize_to_unit_sphere(loaded.mesh), views, up, size);
}

ModelAnalysis ingest_mesh(std::span<const std::byte> bytes, std::string_view format_hint,
                          const IngestSettings& settings, const Comparer& comparer,
                          const IngestProgress& progress) {
  return ingest_loaded_mesh(load_mesh_memory(bytes, format_hint, settings.load), settings, comparer,
                            progress);
}

ModelAnalysis ingest_loaded_mesh(const LoadedMesh& loaded, const IngestSettings& settings,
                                 const Comparer& comparer, const IngestProgress& progress) {
  // Normalize (smallest enclosing sphere to the unit sphere).
  BoundingSphere original;
  const Mesh mesh = normalize_to_unit_sphere(loaded.mesh, &original);
  report(progress, 0.05);

  // Visibility and the viewpoint channel.
  const ChannelAnalysis analysis = analyze_channel(mesh, settings.channel);
  report(progress, 0.55);

  ModelAnalysis result;
  result.mesh = summarize(loaded, mesh, original);
  result.up_axis = settings.up_axis.value_or(format_up_axis(loaded.format));
  result.viewpoints = static_cast<int>(analysis.sphere.size());
  result.width = settings.channel.visibility.width;
  result.height = settings.channel.visibility.height;
  result.totals = channel_totals(analysis.channel);
  report(progress, 0.6);

  // Polygon side: mesh saliency over edge-adjacent triangles (5.6); the descriptor's spheres,
  // viewpoint saliency (5.7) among them, and what queries compare.
  std::vector<double> polygon_saliency;
  result.descriptor = descriptor_from_channel(mesh, analysis, settings.channel, &polygon_saliency);
  result.signature = comparer.signature(result.descriptor);
  result.features = comparer.features(result.signature);
  report(progress, 0.75);
  if (settings.descriptors_only) return result;

  // What the web client shows: best views, a thumbnail from the best one, per-vertex fields.
  result.best_views = best_views_of(analysis, settings);
  if (!result.best_views.empty()) {
    std::vector<std::uint32_t> best;
    for (const BestView& view : result.best_views) best.push_back(view.viewpoint);
    result.guided_tour = guided_tour(analysis.channel, analysis.sphere, best).path;
    ExploratoryTourSettings exploratory;
    exploratory.ratio_threshold = settings.best_view_ratio;
    result.exploratory_tour = exploratory_tour(analysis.channel, analysis.sphere, exploratory).path;
  }
  report(progress, 0.8);
  result.thumbnail_png =
      render_thumbnail(mesh, result.best_views, result.up_axis, settings.thumbnail_size);
  report(progress, 0.9);
  result.vertex_saliency = area_weighted_vertex_values(mesh, polygon_saliency);
  // I(o,V) (5.2) once, for both the AO (6.1) and the PMI fields.
  const std::vector<double> pmi = polygonal_mutual_information(analysis.channel);
  result.vertex_ao = area_weighted_vertex_values(
      mesh, ambient_occlusion_from_information(pmi, analysis.channel.p_o));
  result.vertex_pmi = area_weighted_vertex_values(mesh, pmi);
  report(progress, 1.0);
  return result;
}

}  // namespace vp

#pragma once
// The ingestion pipeline: from the bytes of a mesh file to everything the store keeps about a model
// (mesh statistics, channel totals, descriptors, best views, thumbnail, per-vertex saliency and
// AO). Pure computation: no storage, no JSON, no logging; throws vp::Error on bad input.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "channel/channel.h"
#include "channel/channel_analysis.h"
#include "channel/viewpoint_measures.h"
#include "mesh/bounding_sphere.h"
#include "mesh/load_mesh.h"
#include "render/up_axis.h"
#include "similarity/dissimilarity.h"
#include "sphere/viewpoint_sphere.h"
#include "visibility/visibility.h"

namespace vp {

struct IngestSettings {
  LoadOptions load;         ///< triangle limit
  ChannelSettings channel;  ///< viewpoints (642), visibility estimator, image, p(V)
  int best_view_count = 6;  ///< at most this many best views
  /// Best views, and the exploratory tour, stop when I(v^,O)/I(V,O) falls below this.
  double best_view_ratio = 0.1;
  int thumbnail_size = 256;  ///< thumbnail width = height, pixels
  /// Up in the thumbnail; nullopt: the format's convention (format_up_axis).
  std::optional<UpAxis> up_axis;
  bool descriptors_only = false;  ///< skip best views, thumbnail, tours and per-vertex values
};

struct MeshSummary {
  std::string format;
  std::size_t triangles = 0;
  std::size_t vertices = 0;
  std::size_t input_triangles = 0;
  std::size_t degenerate_dropped = 0;
  double area = 0;                 ///< surface area of the normalized mesh
  BoundingSphere original_sphere;  ///< smallest enclosing sphere before normalization
};

struct BestView {
  std::uint32_t viewpoint = 0;
  Vec3 position;
  double vmi_merged = 0;  ///< I(v^,O) of the views selected so far, eq. (3.4) on (3.6)
  double ratio = 0;       ///< I(v^,O) / I(V,O)
};

struct ModelAnalysis {
  MeshSummary mesh;
  UpAxis up_axis = UpAxis::plus_y;  ///< the thumbnail's up (the setting, or the format's)
  int viewpoints = 0;
  int width = 0;
  int height = 0;
  ChannelTotals totals;
  Descriptor descriptor;        ///< every sphere of the channel (VMI, saliency, ..., unstability)
  HarmonicSignature signature;  ///< what queries compare (the comparer's spheres and bands)
  std::vector<float> features;  ///< the prefilter's lower-bound features of the signature
  std::vector<BestView> best_views;
  std::vector<std::uint8_t> thumbnail_png;
  std::vector<double> vertex_saliency;     ///< #V mesh saliency at the vertices (area-weighted)
  std::vector<double> vertex_ao;           ///< #V information-theoretic AO at the vertices
  std::vector<std::uint32_t> guided_tour;  ///< viewpoint ids of the guided tour (4.2.1)
  std::vector<std::uint32_t> exploratory_tour;  ///< viewpoint ids of the exploratory tour (4.2.2)
  std::vector<double> vertex_pmi;  ///< #V polygonal mutual information I(o,V) (5.2), area-weighted
};

/// Called on the calling thread between stages with the fraction done (0..1); it may throw to
/// abandon the analysis (e.g. at shutdown).
using IngestProgress = std::function<void(double)>;

/// The best view a picture of the model is taken from: the first of `views` (best first) that does
/// not look from well below the model (a chair is shown from its side or above, not by its legs),
/// or the first when all do; nullopt when there is none.
std::optional<BestView> picture_view(std::span<const BestView> views, UpAxis up);

/// The thumbnail of a normalized mesh: a size x size PNG from picture_view(views, up), `up` up;
/// empty when there is no view.
std::vector<std::uint8_t> render_thumbnail(const Mesh& normalized, std::span<const BestView> views,
                                           UpAxis up, int size);

/// The thumbnail of a stored mesh file, read and normalized as ingestion does (to draw it again
/// with another up axis).
std::vector<std::uint8_t> render_thumbnail_of_file(std::span<const std::byte> bytes,
                                                   std::string_view format, const LoadOptions& load,
                                                   std::span<const BestView> views, UpAxis up,
                                                   int size);

/// Loads, validates, normalizes and analyzes a mesh given as file bytes (`format_hint` an extension
/// or empty to sniff); `comparer` (the one queries use) makes the signature and features.
ModelAnalysis ingest_mesh(std::span<const std::byte> bytes, std::string_view format_hint,
                          const IngestSettings& settings, const Comparer& comparer,
                          const IngestProgress& progress = {});
/// The same for a mesh already loaded and validated (load_mesh_memory with `settings.load`): what
/// ingest_mesh does after the load.
ModelAnalysis ingest_loaded_mesh(const LoadedMesh& loaded, const IngestSettings& settings,
                                 const Comparer& comparer, const IngestProgress& progress = {});

}  // namespace vp

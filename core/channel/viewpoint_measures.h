#pragma once
// Viewpoint quality measures on the viewpoint channel (thesis ch. 2.2 and 3).
#include <cstddef>
#include <span>
#include <vector>

#include "channel/channel.h"
#include "sphere/viewpoint_sphere.h"

namespace vp {

struct ChannelTotals {
  double H_O = 0;          ///< H(O), entropy of p(O)
  double H_O_given_V = 0;  ///< H(O|V), eq. (3.2)
  double I_VO = 0;         ///< I(V,O), eq. (3.3)
};

/// H(O), H(O|V) and I(V,O) of the channel.
ChannelTotals channel_totals(const ViewpointChannel& channel);

/// Viewpoint entropy H(O|v), eq. (2.8) (background not counted).
double viewpoint_entropy(const ViewpointChannel& channel, std::size_t v);

/// Viewpoint mutual information I(v,O) = KL(p(O|v) | p(O)), eq. (3.4); lower is better.
double viewpoint_mutual_information(const ViewpointChannel& channel, std::size_t v);

/// Viewpoint Kullback-Leibler distance KL_v to the actual areas, eq. (2.9). `triangle_areas` #F.
double viewpoint_kullback_leibler(const ViewpointChannel& channel, std::size_t v,
                                  std::span<const double> triangle_areas);

/// Heuristic measure C(v) of Plemenos and Benayada, eq. (2.7): visible fraction of polygons plus
/// the fraction of the image the object covers (as solid angle). Higher is better.
double heuristic_measure(const ViewpointChannel& channel, std::size_t v, double view_solid_angle);

/// I(v,O) of every viewpoint (#N), computed in parallel.
std::vector<double> all_viewpoint_mutual_information(const ViewpointChannel& channel);

/// I(V,O) = sum_v p(v) I(v,O), eq. (3.3), from `vmi` I(v,O) of every viewpoint (#N); the same sum
/// as channel_totals' I_VO.
double channel_mutual_information(const ViewpointChannel& channel, std::span<const double> vmi);

/// Every viewpoint's measures, one #N sphere each (the viewpoint side of ch. 2-3; unstability,
/// which needs the sphere's layout, is unstability_sphere).
struct ViewpointMeasureSpheres {
  std::vector<double> vmi;        ///< I(v,O), eq. (3.4)
  std::vector<double> entropy;    ///< VE H(O|v), eq. (2.8)
  std::vector<double> kullback;   ///< VKL, eq. (2.9)
  std::vector<double> heuristic;  ///< HM, eq. (2.7)
};

/// All the measures of every viewpoint, in parallel. `triangle_areas` #F (for VKL),
/// `view_solid_angle` the camera's (for HM).
ViewpointMeasureSpheres measure_every_viewpoint(const ViewpointChannel& channel,
                                                std::span<const double> triangle_areas,
                                                double view_solid_angle);

/// Viewpoint dissimilarity D(vi,vj) by the merging form, eq. (3.8).
double viewpoint_dissimilarity(const ViewpointChannel& channel, std::size_t vi, std::size_t vj);

/// The same dissimilarity by its Jensen-Shannon form, eq. (3.9).
double viewpoint_dissimilarity_js(const ViewpointChannel& channel, std::size_t vi, std::size_t vj);
/// The same with H(O|vi) and H(O|vj) of eq. (2.8) given (viewpoint_entropy), for callers that
/// compare one viewpoint with many.
double viewpoint_dissimilarity_js(const ViewpointChannel& channel, std::size_t vi, std::size_t vj,
                                  double entropy_i, double entropy_j);

/// Viewpoint unstability U(v), eq. (3.10): mean dissimilarity to the icosphere neighbours.
double viewpoint_unstability(const ViewpointChannel& channel, const ViewpointSphere& sphere,
                             std::size_t v);

/// The mean of theta^2 (rad^2) over every pair of neighbouring viewpoints of the sphere.
double mean_squared_neighbour_angle(const ViewpointSphere& sphere);

/// U(v) of (3.10) with each neighbour's D(v, v_j) (3.8) scaled by mean(theta^2) / theta_ij^2.
/// Between near viewpoints D grows as theta^2 (a JS divergence of nearby distributions), and the
/// icosphere's neighbour angles are not equal (theta^2 varies 1.37x at 642 viewpoints): the plain
/// mean of (3.10) carries that pattern of the layout, this one measures the change per angle on
/// the scale of (3.10). Equals (3.10) on a layout of equal neighbour angles.
double spacing_normalized_unstability(const ViewpointChannel& channel,
                                      const ViewpointSphere& sphere, std::size_t v,
                                      double mean_squared_angle);

/// spacing_normalized_unstability of every viewpoint (#N), in parallel.
std::vector<double> unstability_sphere(const ViewpointChannel& channel,
                                       const ViewpointSphere& sphere);

/// A merged ("virtual") viewpoint v^ = v_i (+) v_j (+) ... (3.5, 3.6) as a dense #F distribution.
struct MergedViewpoint {
  double p = 0;                  ///< p(v^) = sum of the merged p(v), eq. (3.5)
  std::vector<double> weighted;  ///< #F w(o) = sum of p(v) p(o|v) over merged viewpoints
  std::vector<double> terms;     ///< #F w(o) log2(w(o)/p(o)), kept with `weighted`
  double weighted_log_sum = 0;   ///< sum_o of `terms`; I(v^,O) = this / p - log2 p
};

/// An empty merge over #F triangles.
MergedViewpoint empty_merge(std::size_t triangle_count);
/// Adds viewpoint v to the merge (3.5, 3.6).
void merge_into(MergedViewpoint& merged, const ViewpointChannel& channel, std::size_t v);
/// I(v^,O) of a merged viewpoint, eq. (3.4) on p(O|v^) of (3.6).
double merged_mutual_information(const MergedViewpoint& merged, const ViewpointChannel& channel);
/// I(v^,O) of the merge plus viewpoint v, without changing the merge (for greedy selection).
double merged_mutual_information_with(const MergedViewpoint& merged,
                                      const ViewpointChannel& channel, std::size_t v);
/// S = sum_o w log2(w/p(o)) of the merge plus viewpoint v (the merge unchanged): what
/// merged_mutual_information_with turns into I(v^,O) by mutual_information_of_merge.
double merged_log_sum_with(const MergedViewpoint& merged, const ViewpointChannel& channel,
                           std::size_t v);
/// I(v^,O) = S/p(v^) - log2 p(v^) (3.4 on 3.6) of a merge of probability p and sum S, at least 0
/// (0 for p = 0). Increasing in S.
double mutual_information_of_merge(double p, double log_sum);
/// What viewpoint v alone adds to S, from its I(v,O) (3.4): pv log2(pv) sum_o p(o|v) + pv I(v,O);
/// equal to merged_log_sum_with on an empty merge up to rounding. 0 for p(v) = 0.
double merged_log_sum_of_single_view(const ViewpointChannel& channel, std::size_t v, double vmi);

}  // namespace vp

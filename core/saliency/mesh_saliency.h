#pragma once
// The polygon side of the viewpoint channel (thesis ch. 5): polygonal dissimilarity, mesh saliency,
// viewpoint saliency and the extended viewpoint mutual information that takes polygon importance.
//
// Everything is computed from the sparse forward channel p(O|V), row by row, with p(v|o) obtained
// by Bayes (p(v|o) = p(v) p(o|v) / p(o)); no dense #N x #F matrix and no transpose are built.
#include <cstdint>
#include <span>
#include <vector>

#include "channel/channel.h"

namespace vp {

/// Polygonal dissimilarity D(oi,oj) by the merging form, eq. (5.4):
/// p(oi)/p(ô) I(oi,V) + p(oj)/p(ô) I(oj,V) - I(ô,V), with ô = oi ⊕ oj. 0 when both are unseen.
double polygonal_dissimilarity(const ViewpointChannel& channel, std::uint32_t oi, std::uint32_t oj);

/// The same dissimilarity as the Jensen-Shannon divergence of p(V|oi) and p(V|oj) with weights
/// p(oi)/p(ô) and p(oj)/p(ô), eq. (5.5).
double polygonal_dissimilarity_js(const ViewpointChannel& channel, std::uint32_t oi,
                                  std::uint32_t oj);

/// Mesh saliency S(o,V) of every triangle (#F values >= 0), eq. (5.6): the mean polygonal
/// dissimilarity between o and its neighbours. `neighbours` holds #F lists of triangle ids (from
/// edge_adjacent_triangles or vertex_ring_triangles of mesh/adjacency.h); a triangle without
/// neighbours gets 0. All pair dissimilarities come from one parallel pass over the viewpoint rows.
std::vector<double> mesh_saliency(const ViewpointChannel& channel,
                                  const std::vector<std::vector<std::uint32_t>>& neighbours);

/// Viewpoint saliency S(v,O) = sum_o S(o,V) p(v|o) of every viewpoint (#N values), eq. (5.7).
/// `polygon_saliency` #F values (from mesh_saliency).
std::vector<double> viewpoint_saliency(const ViewpointChannel& channel,
                                       std::span<const double> polygon_saliency);

/// Importance-weighted target distribution p'(o) = p(o) i(o) / sum_o p(o) i(o) (#F), eq. (5.9).
/// `importance` #F values >= 0. Throws invalid_argument when no seen polygon has importance.
std::vector<double> extended_target_distribution(const ViewpointChannel& channel,
                                                 std::span<const double> importance);

/// Extended viewpoint mutual information I'(v,O) = sum_o p(o|v) log p(o|v)/p'(o) of every viewpoint
/// (#N values), eqs. (5.8, 5.9). Polygons of zero importance are left out of the sum (the thesis's
/// convention), so with a constant importance it equals the VMI I(v,O).
std::vector<double> extended_viewpoint_mutual_information(const ViewpointChannel& channel,
                                                          std::span<const double> importance);

}  // namespace vp

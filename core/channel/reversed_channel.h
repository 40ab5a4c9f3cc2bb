#pragma once
// The reversed channel O -> V (thesis 5.1): p(V|O) by Bayes, p(v|o) = p(v) p(o|v) / p(o), and the
// polygonal mutual information. Computed row by row from the forward channel, with no transpose
// kept.
#include <cstddef>
#include <vector>

#include "channel/channel.h"

namespace vp {

/// Polygonal mutual information I(o,V) of every triangle (#F), eq. (5.2); 0 for unseen triangles.
std::vector<double> polygonal_mutual_information(const ViewpointChannel& channel);

/// I(O,V) = sum_o p(o) I(o,V), eq. (5.1); equals I(V,O).
double reversed_mutual_information(const ViewpointChannel& channel);

/// p(V|o) of one triangle as a dense #N distribution (zero vector for an unseen triangle).
std::vector<double> viewpoint_given_polygon(const ViewpointChannel& channel, std::size_t o);

/// H(V), entropy of the input distribution.
double input_entropy(const ViewpointChannel& channel);

}  // namespace vp

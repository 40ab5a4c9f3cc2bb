#pragma once
// The viewpoint channel V -> O (thesis 3.1): input p(V), transition p(O|V) (sparse rows, from the
// projected areas), output p(O) (3.1). Logs are base 2 and 0 log 0 = 0 throughout.
#include <cstdint>
#include <span>
#include <vector>

#include "visibility/projected_areas.h"

namespace vp {

enum class InputDistribution {
  area,     ///< p(v) proportional to the object's projected area at v (thesis default)
  uniform,  ///< p(v) = 1/N
};

struct ViewpointChannel {
  std::vector<double> p_v;        ///< #N input distribution p(V)
  std::vector<double> p_o;        ///< #F output distribution p(O), eq. (3.1)
  ProjectedAreas conditional;     ///< rows: p(o|v) (sum 1 per row); areas field holds p(o|v)
  std::vector<double> view_area;  ///< #N total projected area a_t(v) (sr) of each row
  std::vector<std::uint32_t> visible_count;  ///< #N visible triangles per viewpoint

  std::size_t viewpoint_count() const { return p_v.size(); }
  std::size_t triangle_count() const { return p_o.size(); }
};

/// Builds the channel from projected areas. Throws bad_input when no viewpoint sees anything.
/// A viewpoint that sees nothing has no p(O|v), so it gets p(v) = 0 whatever the input distribution
/// (uniform is then 1/N over the viewpoints that see the object).
ViewpointChannel make_channel(ProjectedAreas areas, InputDistribution input);

/// Builds the channel with a caller-given importance per viewpoint (#N values >= 0, not all zero),
/// normalized to p(V).
ViewpointChannel make_channel(ProjectedAreas areas, std::span<const double> importance);

/// Returns the channel with a new input distribution p(V) (normalized), recomputing p(O).
ViewpointChannel with_input_distribution(ViewpointChannel channel,
                                         std::span<const double> importance);

/// p(O) = sum_v p(v) p(O|v), eq. (3.1).
std::vector<double> output_distribution(const ProjectedAreas& conditional,
                                        std::span<const double> p_v);

}  // namespace vp

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "mesh/bounding_sphere.h"
#include "mesh/load_mesh.h"
#include "similarity/compute_descriptor.h"
#include "similarity/dissimilarity.h"
#include "similarity/retrieval_metrics.h"
#include "similarity/shape_families.h"

namespace vp {
namespace {

TEST(ShapeFamilies, AreValidDeterministicMeshes) {
  const auto models = make_shape_families(4, 1);
  ASSERT_EQ(models.size(), 16u);
  for (const auto& m : models) {
    const LoadedMesh valid = validate_mesh(m.mesh);
    EXPECT_EQ(valid.degenerate_dropped, 0u) << m.name;
    EXPECT_GT(m.mesh.triangles.size(), 100u) << m.name;
  }
  EXPECT_EQ(make_shape_families(4, 1)[5].mesh.vertices, models[5].mesh.vertices);
  EXPECT_NE(make_shape_families(4, 2)[5].mesh.vertices, models[5].mesh.vertices);
}

// Thesis fig. 7.9: with the combined descriptor, the first four results for the first model of each
// family (itself and the three others) are its family.
TEST(ShapeFamilies, CombinedDescriptorRanksFamilyMembersFirst) {
  ChannelSettings channel;
  channel.viewpoints = 162;
  channel.visibility.width = 160;
  channel.visibility.height = 120;
  const auto models = make_shape_families(4, 1);
  std::vector<Descriptor> descriptors;
  std::vector<std::string> labels;
  for (const auto& m : models) {
    descriptors.push_back(compute_descriptor(normalize_to_unit_sphere(m.mesh), channel));
    labels.push_back(m.family);
  }
  const Comparer comparer(2, SimilaritySettings{});
  const DissimilarityMatrices matrices = dissimilarity_matrices(comparer, descriptors);
  for (std::size_t first = 0; first < models.size(); first += 4) {
    std::vector<std::size_t> order(models.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](auto a, auto b) { return matrices.d[first][a] < matrices.d[first][b]; });
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_EQ(labels[order[k]], labels[first])
          << models[first].name << " result " << k << " is " << models[order[k]].name;
    }
  }
  const RetrievalScores combined = retrieval_scores(matrices.d, labels);
  const RetrievalScores vmi = retrieval_scores(matrices.sphere(SphereKind::vmi), labels);
  const RetrievalScores saliency = retrieval_scores(matrices.sphere(SphereKind::saliency), labels);
  std::printf("NN/FT/DCG vmi %.2f %.2f %.2f saliency %.2f %.2f %.2f combined %.2f %.2f %.2f\n",
              vmi.nearest_neighbor, vmi.first_tier, vmi.dcg, saliency.nearest_neighbor,
              saliency.first_tier, saliency.dcg, combined.nearest_neighbor, combined.first_tier,
              combined.dcg);
  EXPECT_GE(combined.first_tier, std::min(vmi.first_tier, saliency.first_tier));
}

}  // namespace
}  // namespace vp

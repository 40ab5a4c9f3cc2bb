#include "query/similarity_search.h"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace vp::server {
namespace {

std::vector<float> to_floats(std::span<const double> values) {
  return std::vector<float>(values.begin(), values.end());
}

}  // namespace

SimilaritySearch::SimilaritySearch(int sphere_level, const SimilaritySettings& similarity_settings,
                                   std::size_t prefilter_candidates, Store& store,
                                   FeatureIndex& index)
    : comparer_(sphere_level, similarity_settings),
      prefilter_candidates_(prefilter_candidates),
      store_(store),
      index_(index) {}

QueryDescriptor SimilaritySearch::from_spheres(std::span<const double> vmi,
                                               std::span<const double> saliency,
                                               std::vector<double> features) const {
  QueryDescriptor query;
  query.descriptor.vmi = to_floats(vmi);
  query.descriptor.saliency = to_floats(saliency);
  query.features = std::move(features);
  return query;
}

std::optional<QueryDescriptor> SimilaritySearch::stored(const std::string& id) const {
  auto descriptor = store_.descriptor(id);
  if (!descriptor) return std::nullopt;
  return from_spheres(descriptor->vmi_sphere, descriptor->saliency_sphere,
                      std::move(descriptor->features));
}

std::vector<Match> SimilaritySearch::search(const QueryDescriptor& query, std::size_t k,
                                            bool exhaustive) const {
  // Candidates: everything, or the prefilter's nearest (at least k, so k results are possible).
  std::vector<std::string> candidates;
  if (exhaustive) {
    for (const auto& [id, features] : store_.all_features()) candidates.push_back(id);
  } else {
    for (const Neighbour& n : index_.nearest(query.features, std::max(prefilter_candidates_, k))) {
      candidates.push_back(n.id);
    }
  }
  // Registration is the cost of a query; candidates are independent, so spread them over cores.
  std::vector<std::optional<Match>> scored(candidates.size());
  const std::size_t viewpoints = query.descriptor.viewpoint_count();
  tbb::parallel_for(std::size_t{0}, candidates.size(), [&](std::size_t i) {
    const auto candidate = stored(candidates[i]);
    if (!candidate || candidate->descriptor.viewpoint_count() != viewpoints) return;
    const Dissimilarity dissimilarity = comparer_.compare(query.descriptor, candidate->descriptor);
    scored[i] = Match{candidates[i],
                      "",
                      dissimilarity.d,
                      dissimilarity.d_vmi,
                      dissimilarity.d_saliency,
                      dissimilarity.vmi.rotation};
  });
  std::vector<Match> matches;
  for (auto& match : scored) {
    if (match) matches.push_back(std::move(*match));
  }
  // Ties (e.g. identical spheres) fall back to the id, so the order is reproducible.
  std::sort(matches.begin(), matches.end(),
            [](const Match& a, const Match& b) { return a.d != b.d ? a.d < b.d : a.id < b.id; });
  if (matches.size() > k) matches.resize(k);
  for (Match& match : matches) {
    if (const auto model = store_.find_model(match.id)) match.name = model->name;
  }
  return matches;
}

}  // namespace vp::server

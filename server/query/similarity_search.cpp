#include "query/similarity_search.h"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace vp::server {

std::vector<double> index_features(std::span<const float> features) {
  return std::vector<double>(features.begin(), features.end());
}

SimilaritySearch::SimilaritySearch(int sphere_level, const SimilaritySettings& similarity_settings,
                                   std::size_t prefilter_candidates, Store& store,
                                   FeatureIndex& index)
    : comparer_(sphere_level, similarity_settings),
      signature_key_(comparer_.signature_key()),
      prefilter_candidates_(prefilter_candidates),
      store_(store),
      index_(index) {}

QueryDescriptor SimilaritySearch::from_signature(HarmonicSignature signature) const {
  QueryDescriptor query;
  query.features = comparer_.features(signature);
  query.signature = std::move(signature);
  return query;
}

std::optional<QueryDescriptor> SimilaritySearch::stored(const std::string& id) const {
  auto stored = store_.descriptor(id);
  // Models of another sphere size (a server run with other --viewpoints) are not comparable.
  if (!stored || stored->descriptor.viewpoint_count() != comparer_.viewpoint_count()) {
    return std::nullopt;
  }
  if (stored->signature_key != signature_key_) {
    return from_signature(comparer_.signature(stored->descriptor));
  }
  return from_signature(std::move(stored->signature));
}

std::vector<Match> SimilaritySearch::search(const QueryDescriptor& query, std::size_t k,
                                            bool exhaustive) const {
  // Candidates: everything, or the prefilter's nearest (at least k, so k results are possible).
  std::vector<std::string> candidates;
  if (exhaustive) {
    for (const auto& row : store_.all_signatures()) candidates.push_back(row.id);
  } else {
    for (const Neighbour& n :
         index_.nearest(index_features(query.features), std::max(prefilter_candidates_, k))) {
      candidates.push_back(n.id);
    }
  }
  // Registration is the cost of a query; candidates are independent, so spread them over cores.
  std::vector<std::optional<Match>> scored(candidates.size());
  tbb::parallel_for(std::size_t{0}, candidates.size(), [&](std::size_t i) {
    const auto candidate = stored(candidates[i]);
    if (!candidate) return;
    const Dissimilarity r = comparer_.compare(query.signature, candidate->signature);
    scored[i] = Match{candidates[i], "", r.d, r.d_vmi, r.d_saliency, r.rotation};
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

std::vector<std::int64_t> prepare_index(Store& store, FeatureIndex& index,
                                        const Comparer& comparer) {
  const std::string key = comparer.signature_key();
  std::vector<std::pair<std::string, std::vector<double>>> rows;
  for (auto& row : store.all_signatures()) {
    if (row.signature_key != key) {
      const auto stored = store.descriptor(row.id);
      // Deleted meanwhile, or of another sphere size (not comparable: not indexed).
      if (!stored || stored->descriptor.viewpoint_count() != comparer.viewpoint_count()) continue;
      row.signature = comparer.signature(stored->descriptor);
      store.replace_signature(row.id, row.signature, key);
    }
    rows.emplace_back(row.id, index_features(comparer.features(row.signature)));
  }
  index.rebuild(rows);
  std::vector<std::int64_t> jobs;
  for (const ModelRecord& model : store.models_without_descriptor()) {
    if (store.active_reanalysis(model.id)) continue;  // requeued with the unfinished jobs
    jobs.push_back(store.create_reanalysis_job(model).id);
  }
  return jobs;
}

}  // namespace vp::server

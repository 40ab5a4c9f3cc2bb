#include "collection_figures.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "bench_support.h"
#include "mesh/bounding_sphere.h"
#include "mesh/load_mesh.h"
#include "similarity/compute_descriptor.h"
#include "similarity/descriptor_cache.h"

namespace vp::bench {

LabelledSet read_labelled_set(const std::filesystem::path& dir) {
  LabelledSet set;
  set.name = dir.filename().string();
  std::ifstream in(dir / "labels.tsv");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string relpath, label;
    if (!std::getline(fields, relpath, '\t') || !std::getline(fields, label, '\t')) continue;
    set.paths.push_back(dir / relpath);
    set.labels.push_back(label);
  }
  return set;
}

std::vector<Descriptor> descriptors_of(const LabelledSet& set, const ChannelSettings& settings,
                                       const std::optional<std::filesystem::path>& cache_path) {
  std::optional<DescriptorCache> cache;
  if (cache_path) cache.emplace(*cache_path);
  std::vector<Descriptor> out;
  for (const auto& path : set.paths) {
    const std::uint64_t hash = file_content_hash(path);
    if (cache) {
      if (auto found = cache->find(hash, settings)) {
        out.push_back(std::move(*found));
        continue;
      }
    }
    const Mesh mesh = normalize_to_unit_sphere(load_mesh_file(path, LoadOptions{}).mesh);
    out.push_back(compute_descriptor(mesh, settings));
    if (cache) {
      cache->insert(hash, out.back());
      cache->save();
    }
  }
  return out;
}

Matrix distance_matrix(const Comparer& comparer, const std::vector<HarmonicSignature>& s,
                       double* ms_per_pair) {
  const std::size_t m = s.size();
  Matrix d(m, std::vector<double>(m, 0.0));
  const double cpu = process_cpu_seconds();
  tbb::parallel_for(std::size_t{0}, m, [&](std::size_t i) {
    for (std::size_t j = i + 1; j < m; ++j) d[i][j] = comparer.compare(s[i], s[j]).d;
  });
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < i; ++j) d[i][j] = d[j][i];
  }
  if (ms_per_pair && m > 1) {
    *ms_per_pair = 1000 * (process_cpu_seconds() - cpu) / (0.5 * static_cast<double>(m * (m - 1)));
  }
  return d;
}

Separation separation(const Matrix& d, const std::vector<std::string>& labels) {
  const std::size_t m = d.size();
  double within = 0, between = 0;
  std::size_t n_within = 0, n_between = 0;
  std::vector<double> nearest;
  for (std::size_t i = 0; i < m; ++i) {
    double same = 1e300, other = 1e300;
    for (std::size_t j = 0; j < m; ++j) {
      if (i == j) continue;
      if (labels[i] == labels[j]) {
        within += d[i][j], ++n_within, same = std::min(same, d[i][j]);
      } else {
        between += d[i][j], ++n_between, other = std::min(other, d[i][j]);
      }
    }
    if (same < 1e300 && other < 1e300 && other > 0) nearest.push_back(same / other);
  }
  Separation s;
  s.within = n_within ? within / static_cast<double>(n_within) : 0;
  s.between = n_between ? between / static_cast<double>(n_between) : 0;
  if (!nearest.empty()) s.nearest = percentile(nearest, 0.5);
  return s;
}

NeighbourHardness neighbour_hardness(const Matrix& d, std::size_t k,
                                     const std::vector<std::string>* labels) {
  std::vector<double> dimension, contrast;
  for (std::size_t i = 0; i < d.size(); ++i) {
    std::vector<double> others;
    double sum = 0;
    for (std::size_t j = 0; j < d.size(); ++j) {
      if (j == i || (labels && (*labels)[i] == (*labels)[j])) continue;
      others.push_back(d[i][j]);
      sum += d[i][j];
    }
    if (others.size() < k || k == 0) continue;
    std::partial_sort(others.begin(), others.begin() + static_cast<std::ptrdiff_t>(k),
                      others.end());
    const double kth = others[k - 1];
    if (others.front() <= 0 || kth <= 0) continue;  // duplicates: no dimension to estimate
    double logs = 0;
    for (std::size_t n = 0; n < k; ++n) logs += std::log(others[n] / kth);
    if (logs < 0) dimension.push_back(-static_cast<double>(k) / logs);
    contrast.push_back(sum / static_cast<double>(others.size()) / kth);
  }
  auto median = [](const std::vector<double>& v) { return v.empty() ? 0.0 : percentile(v, 0.5); };
  return {median(dimension), median(contrast)};
}

std::vector<std::string> band_spectrum(const std::vector<HarmonicSignature>& signatures) {
  std::vector<std::string> lines;
  if (signatures.empty()) return lines;
  const HarmonicSignature& first = signatures.front();
  for (std::size_t k = 0; k < first.kinds.size(); ++k) {
    std::vector<double> share(static_cast<std::size_t>(first.bands) + 1, 0.0);
    for (const auto& s : signatures) {
      const std::vector<double> norms = s.band_norms(k);
      double total = 0;
      for (double n : norms) total += n * n;
      for (std::size_t l = 0; l < norms.size(); ++l) {
        if (total > 0) share[l] += norms[l] * norms[l] / total;
      }
    }
    std::string line = sphere_name(first.kinds[k]);
    for (double x : share) {
      char cell[16];
      std::snprintf(cell, sizeof cell, " %.3f", x / static_cast<double>(signatures.size()));
      line += cell;
    }
    lines.push_back(line);
  }
  return lines;
}

}  // namespace vp::bench

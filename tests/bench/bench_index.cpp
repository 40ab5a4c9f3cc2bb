// The in-memory index on real labelled shapes (../shared/data/furniture and any other set given):
// what half-precision coefficients do to retrieval scores (NN, FT, ST, E, DCG, against float32),
// how tight the prefilter's lower bounds are, what recall@10 against exhaustive registration the
// prefilter reaches for each candidate budget K and how many registrations its exact stopping rule
// needs, and how far apart same-class descriptors are (the figures bench_server's synthetic
// descriptors are made to match). Usage: bench_index [DIR [CACHE]]... (a DIR holds labels.tsv:
// relpath and class columns; descriptors at the defaults, cached in CACHE when given).
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <tuple>
#include "bench_support.h"
#include "index/half_float.h"
#include "mesh/bounding_sphere.h"
#include "mesh/load_mesh.h"
#include "query/best_matches.h"
#include "query/low_band_bound.h"
#include "similarity/compute_descriptor.h"
#include "similarity/descriptor_cache.h"
#include "similarity/dissimilarity.h"
#include "similarity/retrieval_metrics.h"
#include "similarity/sphere_weights.h"
#include "similarity/spherical_harmonic_fit.h"

namespace {

using namespace vp;

struct LabelledSet {
  std::string name;
  std::vector<std::filesystem::path> paths;
  std::vector<std::string> labels;
};

// labels.tsv: a header, then relpath TAB class TAB ...
LabelledSet read_labels(const std::filesystem::path& dir) {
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

HarmonicSignature rounded_to_half(HarmonicSignature s) {
  for (float& c : s.coefficients) c = server::half_to_float(server::float_to_half(c));
  return s;
}

using Matrix = std::vector<std::vector<double>>;

// D of every pair (symmetric; the comparison is symmetric by construction) and the CPU time per
// pair.
Matrix distances(const Comparer& comparer, const std::vector<HarmonicSignature>& s,
                 double* ms_per_pair) {
  const std::size_t m = s.size();
  Matrix d(m, std::vector<double>(m, 0.0));
  const double cpu = bench::process_cpu_seconds();
  tbb::parallel_for(std::size_t{0}, m, [&](std::size_t i) {
    for (std::size_t j = i + 1; j < m; ++j) d[i][j] = comparer.compare(s[i], s[j]).d;
  });
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < i; ++j) d[i][j] = d[j][i];
  }
  if (ms_per_pair) {
    *ms_per_pair = 1000 * (bench::process_cpu_seconds() - cpu) / (0.5 * double(m) * double(m - 1));
  }
  return d;
}

double feature_distance(const std::vector<float>& a, const std::vector<float>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
  return std::sqrt(sum);
}

void print_scores(const char* what, const RetrievalScores& s) {
  std::printf("  %-22s NN %5.1f  FT %5.1f  ST %5.1f  E %5.1f  DCG %5.1f\n", what,
              100 * s.nearest_neighbor, 100 * s.first_tier, 100 * s.second_tier, 100 * s.e_measure,
              100 * s.dcg);
}

double largest_score_change(const RetrievalScores& a, const RetrievalScores& b) {
  return 100 *
         std::max({std::abs(a.nearest_neighbor - b.nearest_neighbor),
                   std::abs(a.first_tier - b.first_tier), std::abs(a.second_tier - b.second_tier),
                   std::abs(a.e_measure - b.e_measure), std::abs(a.dcg - b.dcg)});
}

// Every model queries the whole set (itself included, as a stored model queries the server).
void prefilter_figures(const Matrix& d, const Matrix& bound, std::size_t k) {
  const std::size_t m = d.size();
  std::vector<std::size_t> budgets{10, 20, 30, 50, 100};
  std::vector<double> recall(budgets.size(), 0.0);
  std::vector<double> needed;
  for (std::size_t q = 0; q < m; ++q) {
    std::vector<std::size_t> truth(m);
    std::iota(truth.begin(), truth.end(), 0);
    std::sort(truth.begin(), truth.end(), [&](std::size_t a, std::size_t b) {
      return d[q][a] != d[q][b] ? d[q][a] < d[q][b] : a < b;
    });
    truth.resize(std::min(k, m));
    std::vector<std::size_t> order(m);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return bound[q][a] != bound[q][b] ? bound[q][a] < bound[q][b] : a < b;
    });
    for (std::size_t b = 0; b < budgets.size(); ++b) {
      std::vector<std::size_t> taken(order.begin(),
                                     order.begin() + std::min(m, std::max(budgets[b], k)));
      std::sort(taken.begin(), taken.end(), [&](std::size_t x, std::size_t y) {
        return d[q][x] != d[q][y] ? d[q][x] < d[q][y] : x < y;
      });
      taken.resize(std::min(k, taken.size()));
      std::size_t hits = 0;
      for (std::size_t t : taken) hits += std::count(truth.begin(), truth.end(), t);
      recall[b] += double(hits) / double(truth.size());
    }
    // The exact rule: register in bound order until the k-th best D is at most the next bound.
    server::BestMatches<std::size_t> top(k);
    std::size_t registered = 0;
    for (std::size_t i = 0; i < m; ++i) {
      if (top.proves_exact(bound[q][order[i]])) break;
      top.offer(order[i], d[q][order[i]]);
      ++registered;
    }
    needed.push_back(double(registered));
  }
  for (std::size_t b = 0; b < budgets.size(); ++b) {
    std::printf("  prefilter K=%-3zu recall@%zu %.3f\n", budgets[b], k, recall[b] / double(m));
  }
  std::sort(needed.begin(), needed.end());
  std::printf(
      "  exact stopping rule: registrations per query median %.0f, p90 %.0f, max %.0f (of %zu)\n",
      needed[needed.size() / 2], needed[needed.size() * 9 / 10], needed.back(), m);
}

// How far apart same-class descriptors are, against other classes.
void separation_figures(const Matrix& d, const Matrix& bound, const std::vector<std::string>& l) {
  const std::size_t m = d.size();
  double within = 0, between = 0, tight_within = 0, tight_between = 0;
  std::size_t n_within = 0, n_between = 0;
  std::vector<double> nearest_ratio;
  for (std::size_t i = 0; i < m; ++i) {
    double same = 1e300, other = 1e300;
    for (std::size_t j = 0; j < m; ++j) {
      if (i == j) continue;
      const double ratio = d[i][j] > 0 ? bound[i][j] / d[i][j] : 1.0;
      if (l[i] == l[j]) {
        within += d[i][j], tight_within += ratio, ++n_within;
        same = std::min(same, d[i][j]);
      } else {
        between += d[i][j], tight_between += ratio, ++n_between;
        other = std::min(other, d[i][j]);
      }
    }
    if (same < 1e300) nearest_ratio.push_back(same / other);
  }
  std::sort(nearest_ratio.begin(), nearest_ratio.end());
  std::printf(
      "  separation: mean D within class %.2f, between classes %.2f (ratio %.3f); nearest "
      "same-class D / nearest other-class D median %.3f\n",
      within / double(n_within), between / double(n_between),
      (within / double(n_within)) / (between / double(n_between)),
      nearest_ratio[nearest_ratio.size() / 2]);
  std::printf("  lower bound / D: within class %.3f, between classes %.3f\n",
              tight_within / double(n_within), tight_between / double(n_between));
}

// The mean share of each band in the energy of each sphere (z-scored spheres: bands 1..L).
void print_spectrum(const std::vector<HarmonicSignature>& signatures) {
  const HarmonicSignature& first = signatures.front();
  for (std::size_t k = 0; k < first.kinds.size(); ++k) {
    std::vector<double> share(static_cast<std::size_t>(first.bands) + 1, 0.0);
    for (const auto& s : signatures) {
      const std::vector<double> norms = s.band_norms(k);
      double total = 0;
      for (double n : norms) total += n * n;
      for (std::size_t l = 0; l < norms.size(); ++l) share[l] += norms[l] * norms[l] / total;
    }
    std::printf("  band energy of %s:", sphere_name(first.kinds[k]));
    for (double x : share) std::printf(" %.3f", x / double(signatures.size()));
    std::printf("\n");
  }
}

void bench_set(const LabelledSet& set, const std::optional<std::filesystem::path>& cache,
               const SimilaritySettings& similarity) {
  const ChannelSettings channel;
  const Comparer comparer(level_for_viewpoint_count(channel.viewpoints), similarity);
  double start = bench::now_seconds();
  const std::vector<Descriptor> descriptors = descriptors_of(set, channel, cache);
  std::printf("%s: %zu models, descriptors in %.1f s; comparer %s\n", set.name.c_str(),
              descriptors.size(), bench::now_seconds() - start, comparer.signature_key().c_str());
  std::vector<HarmonicSignature> full, half;
  std::vector<std::vector<float>> features;
  for (const auto& d : descriptors) {
    full.push_back(comparer.signature(d));
    half.push_back(rounded_to_half(full.back()));
    features.push_back(comparer.features(full.back()));
  }
  print_spectrum(full);
  double ms = 0;
  const Matrix d = distances(comparer, full, &ms);
  const Matrix d_half = distances(comparer, half, nullptr);
  const RetrievalScores s_full = retrieval_scores(d, set.labels);
  const RetrievalScores s_half = retrieval_scores(d_half, set.labels);
  std::printf("  registration %.2f ms CPU per pair\n", ms);
  print_scores("float32 coefficients", s_full);
  print_scores("half coefficients", s_half);
  double worst_relative = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    for (std::size_t j = 0; j < d.size(); ++j) {
      if (d[i][j] > 0)
        worst_relative = std::max(worst_relative, std::abs(d_half[i][j] / d[i][j] - 1));
    }
  }
  std::printf(
      "  half against float32: largest score change %.2f points, largest relative D change %.2e\n",
      largest_score_change(s_full, s_half), worst_relative);
  Matrix bound(d.size(), std::vector<double>(d.size(), 0.0));
  std::size_t violations = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    for (std::size_t j = 0; j < d.size(); ++j) {
      bound[i][j] = feature_distance(features[i], features[j]);
      if (bound[i][j] > d[i][j] * (1 + 1e-4) + 1e-6) ++violations;
    }
  }
  std::printf("  lower bound above D in %zu of %zu ordered pairs\n", violations,
              d.size() * d.size());
  prefilter_figures(d, bound, 10);
  separation_figures(d, bound, set.labels);
  {
    // singular values per band of the weighted spheres' coefficient blocks
    auto svd_features = [&](const HarmonicSignature& s) {
      std::vector<float> out;
      const double root = std::sqrt(double(s.viewpoints) / (4 * 3.14159265358979));
      std::vector<std::size_t> pos;
      std::vector<double> fac;
      for (const auto& w : similarity.weights) {
        if (w.weight <= 0) continue;
        pos.push_back(s.position(w.kind));
        fac.push_back(std::sqrt(w.weight) * root / w.scale);
      }
      for (int l = 0; l <= s.bands; ++l) {
        const std::size_t S = pos.size();
        std::vector<double> g(S * S, 0.0);
        for (std::size_t a = 0; a < S; ++a)
          for (std::size_t b = 0; b < S; ++b) {
            double sum = 0;
            for (int m = -l; m <= l; ++m)
              sum += double(s.sphere(pos[a])[harmonic_index(l, m)]) *
                     s.sphere(pos[b])[harmonic_index(l, m)];
            g[a * S + b] = sum * fac[a] * fac[b];
          }
        if (S == 2) {
          const double tr = g[0] + g[3], det = g[0] * g[3] - g[1] * g[2];
          const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
          out.push_back(float(std::sqrt(std::max(0.0, tr / 2 + disc))));
          out.push_back(float(std::sqrt(std::max(0.0, tr / 2 - disc))));
        } else {
          for (std::size_t a = 0; a < S; ++a) out.push_back(float(std::sqrt(g[a * S + a])));
        }
      }
      return out;
    };
    std::vector<std::vector<float>> f2;
    for (const auto& s : full) f2.push_back(svd_features(s));
    Matrix b2(d.size(), std::vector<double>(d.size(), 0.0));
    std::size_t bad = 0;
    for (std::size_t i = 0; i < d.size(); ++i)
      for (std::size_t j = 0; j < d.size(); ++j) {
        b2[i][j] = feature_distance(f2[i], f2[j]);
        if (b2[i][j] > d[i][j] * (1 + 1e-4) + 1e-6) ++bad;
      }
    std::printf(" singular-value features: bound above D in %zu pairs\n", bad);
    prefilter_figures(d, b2, 10);
    separation_figures(d, b2, set.labels);
  }
  for (auto [low, steps, betas] :
       {std::tuple{3, 8, 4}, std::tuple{4, 10, 5}, std::tuple{4, 12, 6}, std::tuple{4, 16, 8},
        std::tuple{5, 12, 6}, std::tuple{6, 14, 7}}) {
    const server::LowBandBound lbb(comparer, low, steps, betas);
    Matrix lb2(d.size(), std::vector<double>(d.size(), 0.0));
    const double cpu = bench::process_cpu_seconds();
    for (std::size_t i = 0; i < d.size(); ++i)
      for (std::size_t j = 0; j < d.size(); ++j) lb2[i][j] = lbb(full[i], full[j]);
    const double per = 1000 * (bench::process_cpu_seconds() - cpu) / double(d.size() * d.size());
    std::size_t bad = 0;
    for (std::size_t i = 0; i < d.size(); ++i)
      for (std::size_t j = 0; j < d.size(); ++j)
        if (lb2[i][j] > d[i][j] * (1 + 1e-4) + 1e-6) ++bad;
    std::printf(" low bands %d grid %dx%d: %.4f ms per pair, bound above D in %zu pairs\n", low,
                steps, betas, per, bad);
    prefilter_figures(d, lb2, 10);
    separation_figures(d, lb2, set.labels);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::vector<std::pair<std::filesystem::path, std::optional<std::filesystem::path>>> sets;
  SimilaritySettings similarity;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--weights" && i + 1 < argc) {
      similarity.weights = parse_sphere_weights(argv[++i]);
      continue;
    }
    std::optional<std::filesystem::path> cache;
    if (i + 1 < argc && !std::filesystem::is_directory(argv[i + 1])) cache = argv[i + 1];
    sets.emplace_back(argv[i], cache);
    if (cache) ++i;
  }
  if (sets.empty()) {
    const auto furniture = bench::shared_data("furniture");
    if (!furniture) {
      std::printf("bench_index: ../shared/data/furniture absent, skipped\n");
      return 0;
    }
    sets.emplace_back(*furniture, std::nullopt);
  }
  for (const auto& [dir, cache] : sets) bench_set(read_labels(dir), cache, similarity);
  return 0;
}

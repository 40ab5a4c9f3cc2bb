// Retrieval server figures: query latency (p50/p99) and recall@10 of the prefilter against
// exhaustive registration for 1k and 10k stored models (synthetic descriptors: smooth random
// spheres in classes, each model a randomly rotated, noisy member of its class), and ingestion
// throughput of real meshes through the whole pipeline. Usage: bench_server [--quick]
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "bench_support.h"
#include "index/feature_index.h"
#include "mesh/procedural.h"
#include "mesh/write_mesh.h"
#include "pipeline/ingest.h"
#include "query/similarity_search.h"
#include "similarity/rotation.h"
#include "sphere/viewpoint_sphere.h"
#include "store/store.h"

namespace {

using namespace vp;
using namespace vp::server;

/// A smooth function on the sphere: a sum of Gaussian bumps around random centres.
struct SphereField {
  std::vector<Vec3> centres;
  std::vector<double> weights;
  double width = 0.5;

  double at(const Vec3& unit) const {
    double value = 0;
    for (std::size_t i = 0; i < centres.size(); ++i) {
      value += weights[i] * std::exp(-squared_norm(unit - centres[i]) / width);
    }
    return value;
  }
};

Vec3 random_unit(std::mt19937& random) {
  std::normal_distribution<double> normal;
  return normalized(Vec3{normal(random), normal(random), normal(random)});
}

SphereField random_field(std::mt19937& random, double base) {
  std::uniform_real_distribution<double> weight(0.2, 1.0);
  SphereField field;
  for (int i = 0; i < 5; ++i) {
    field.centres.push_back(random_unit(random));
    field.weights.push_back(base * weight(random));
  }
  return field;
}

/// A random pose in SO(3) (the default search registers all of it).
Matrix3 random_rotation(std::mt19937& random) {
  std::normal_distribution<double> normal;
  return rotation_from_quaternion(normal(random), normal(random), normal(random), normal(random));
}

/// A member of a class: the class fields seen through a random rotation, plus noise; every
/// sphere of the descriptor from one of the class's two fields.
Descriptor member(const SphereField& a, const SphereField& b, const ViewpointSphere& sphere,
                  std::mt19937& random, double noise) {
  const Matrix3 rotation = random_rotation(random);
  std::normal_distribution<double> jitter(0, noise);
  Descriptor d;
  d.settings.viewpoints = sphere.size();
  for (SphereKind kind : all_sphere_kinds) {
    const SphereField& field = static_cast<int>(kind) % 2 == 0 ? a : b;
    std::vector<float> values;
    for (const Vec3& p : sphere.positions) {
      values.push_back(
          static_cast<float>(std::max(0.0, field.at(rotation * normalized(p)) + jitter(random))));
    }
    d.set(kind, std::move(values));
  }
  return d;
}

double percentile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const std::size_t i = std::min(values.size() - 1, static_cast<std::size_t>(q * values.size()));
  return values[i];
}

void bench_queries(std::size_t model_count, std::size_t query_count, std::size_t recall_queries) {
  const int level = 3;
  const ViewpointSphere sphere = make_viewpoint_sphere(level);
  const std::size_t classes = std::max<std::size_t>(10, model_count / 20);
  std::mt19937 random(42);
  std::vector<std::pair<SphereField, SphereField>> fields;
  for (std::size_t c = 0; c < classes; ++c) {
    fields.emplace_back(random_field(random, 1.0), random_field(random, 50.0));
  }
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("viewpoint-bench-" + std::to_string(model_count) + "-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  Store store((dir / "bench.db").string());
  FeatureIndex index;
  const SimilaritySettings similarity;
  const Comparer comparer(level, similarity);
  const double load_start = bench::now_seconds();
  for (std::size_t i = 0; i < model_count; ++i) {
    const auto& [a, b] = fields[i % classes];
    ModelAnalysis analysis;
    analysis.mesh.format = "obj";
    analysis.viewpoints = static_cast<int>(sphere.size());
    analysis.descriptor = member(a, b, sphere, random, 0.02);
    analysis.signature = comparer.signature(analysis.descriptor);
    analysis.features = comparer.features(analysis.signature);
    char id[17];
    std::snprintf(id, sizeof id, "%016zx", i);
    const std::string hash = std::string(id) + "hash";
    const auto job = store.create_job(id, "synthetic", hash, "obj", {});
    store.complete_job(job.id,
                       model_record(id, "class-" + std::to_string(i % classes), hash, 0, analysis),
                       {}, analysis, comparer.signature_key());
    index.insert(id, index_features(analysis.features));
  }
  const double load_seconds = bench::now_seconds() - load_start;

  // The same queries for each prefilter size K; exhaustive registration is the ground truth.
  const SimilaritySearch exhaustive(level, similarity, 1, store, index);
  std::vector<QueryDescriptor> queries;
  for (std::size_t q = 0; q < query_count; ++q) {
    const auto& [a, b] = fields[q % classes];
    queries.push_back(
        exhaustive.from_signature(comparer.signature(member(a, b, sphere, random, 0.02))));
  }
  std::vector<std::set<std::string>> truth;
  const double exhaustive_start = bench::now_seconds();
  for (std::size_t q = 0; q < recall_queries; ++q) {
    std::set<std::string> ids;
    for (const auto& m : exhaustive.search(queries[q], 10, true)) ids.insert(m.id);
    truth.push_back(ids);
  }
  const double exhaustive_ms =
      1000 * (bench::now_seconds() - exhaustive_start) / static_cast<double>(recall_queries);
  for (const std::size_t candidates : {10, 20, 50}) {
    const SimilaritySearch search(level, similarity, candidates, store, index);
    std::vector<double> latencies;
    double recall_sum = 0;
    for (std::size_t q = 0; q < query_count; ++q) {
      const double start = bench::now_seconds();
      const auto prefiltered = search.search(queries[q], 10, false);
      latencies.push_back(bench::now_seconds() - start);
      if (q < recall_queries) {
        std::size_t hits = 0;
        for (const auto& m : prefiltered) hits += truth[q].count(m.id);
        recall_sum += static_cast<double>(hits) / static_cast<double>(truth[q].size());
      }
    }
    std::printf("queries  models=%zu K=%zu: p50=%.1f ms p99=%.1f ms recall@10=%.3f (%zu queries)\n",
                model_count, candidates, 1000 * percentile(latencies, 0.5),
                1000 * percentile(latencies, 0.99),
                recall_sum / static_cast<double>(recall_queries), recall_queries);
  }
  std::printf(
      "queries  models=%zu classes=%zu: exhaustive %.0f ms per query; store load %.1f s (%.0f "
      "models/s)\n",
      model_count, classes, exhaustive_ms, load_seconds,
      static_cast<double>(model_count) / load_seconds);
  std::filesystem::remove_all(dir);
}

void bench_ingestion(const char* label, const IngestSettings& settings) {
  const Comparer comparer(level_for_viewpoint_count(settings.channel.viewpoints),
                          SimilaritySettings{});
  const std::vector<std::pair<const char*, Mesh>> meshes = {
      {"torus", make_torus(1.0, 0.35, 48, 24)},
      {"cup", make_cup(1.0, 1.2, 0.1, 48)},
      {"sphere", make_icosphere(3)}};
  std::vector<std::string> files;
  std::size_t triangles = 0;
  const auto dir =
      std::filesystem::temp_directory_path() / ("viewpoint-ingest-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  for (const auto& [name, mesh] : meshes) {
    const auto path = dir / (std::string(name) + ".obj");
    write_obj(mesh, path);
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    files.push_back(text.str());
    triangles += mesh.triangles.size();
  }
  std::filesystem::remove_all(dir);
  const double start = bench::now_seconds();
  for (const std::string& file : files) {
    ingest_mesh(std::as_bytes(std::span(file.data(), file.size())), "obj", settings, comparer);
  }
  const double seconds = bench::now_seconds() - start;
  std::printf("ingest   %s: %zu meshes (%zu triangles) in %.2f s: %.2f models/s\n", label,
              files.size(), triangles, seconds, static_cast<double>(files.size()) / seconds);
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // figures appear as they are measured
  bench_queries(1000, quick ? 20 : 50, quick ? 5 : 10);
  if (!quick) bench_queries(10000, 50, 5);
  IngestSettings small;
  small.channel.viewpoints = 162;
  small.channel.visibility.width = 160;
  small.channel.visibility.height = 120;
  bench_ingestion("162 viewpoints 160x120", small);
  if (!quick) bench_ingestion("642 viewpoints 640x480 (defaults)", IngestSettings{});
  return 0;
}

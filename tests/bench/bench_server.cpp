// Retrieval server figures. Scale: a store of N synthetic models
// (tests/bench/synthetic_collection.h: classes seen in arbitrary SO(3) poses, deformed as much as
// real classes are, with rotated copies) written directly, then the real viewpoint-server started
// on it (start-up time, resident memory) and asked GET /api/models/{id}/similar?k=10 over HTTP one
// query at a time (p50, p99); recall@10 against exhaustive registration, computed here on the same
// signatures by the multi-step search without a budget (exact: it stops only once no model left can
// enter the 10 best). Ingestion: real meshes through the whole pipeline, stage by stage.
//
// Usage: bench_server [--models N] [--queries Q] [--recall-queries R] [--db PATH] [--json]
//                     [--truth bounded|exhaustive] [--no-ingest] [--during-check]
//                     [--server-arg ARG]...
//        bench_server --calibrate [DIR [CACHE]]   (synthetic separation against a real set's)
// The queries wait for the background integrity check of a store over 2 GiB (/healthz says
// "integrity_check":"running" until it ends; minutes at a million models) unless --during-check.
// --db keeps the store (made again only when it does not hold N models; a postgresql:// URL
// measures the PostgreSQL store); with --json the last
// line is {"models","p50_ms","p99_ms","recall_at_10","startup_s","rss_mib"}.
#include <tbb/parallel_for.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>

#include "bench_support.h"
#include "collection_figures.h"
#include "index/feature_distance.h"
#include "index/model_index.h"
#include "index/prepare_index.h"
#include "mesh/procedural.h"
#include "mesh/write_mesh.h"
#include "pipeline/ingest.h"
#include "query/similarity_search.h"
#include "server_process.h"
#include "store/open_store.h"
#include "synthetic_collection.h"

namespace {

using namespace vp;
using namespace vp::server;

struct Options {
  std::size_t models = 10000;
  std::size_t queries = 200;
  std::size_t recall_queries = 50;
  std::string db;
  bool json = false;
  bool ingest = true;
  bool calibrate = false;
  bool exhaustive_truth = false;  ///< --truth exhaustive: register every model (slow) for recall
  std::vector<std::string> calibration_set;  // DIR [CACHE]
  std::vector<std::string> server_args;
  bool during_check = false;  ///< --during-check: query while the background check runs
};

// Resident memory of a process, MiB, from /proc/PID/status ("VmRSS" or the peak "VmHWM").
double process_memory_mib(pid_t pid, const char* field) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(field, 0) == 0) {
      std::istringstream in(line.substr(std::strlen(field) + 1));
      double kib = 0;
      in >> kib;
      return kib / 1024.0;
    }
  }
  return 0;
}

// What the store holds of one synthetic model: the record of every sphere, the signature, the
// model row and its unstability sphere (no file, thumbnail or per-vertex values: they do not enter
// start-up or queries).
ModelAnalysis synthetic_analysis(const bench::SyntheticCollection& collection, std::size_t i,
                                 const Comparer& comparer) {
  ModelAnalysis a;
  a.mesh.format = "obj";
  a.viewpoints = static_cast<int>(comparer.viewpoint_count());
  a.width = 640;
  a.height = 480;
  a.descriptor = collection.descriptor(i, comparer.compared_kinds());
  a.signature = comparer.signature(a.descriptor);
  return a;
}

// Writes models [0, n) in batches, made in parallel.
void fill_store(Store& store, const bench::SyntheticCollection& collection, std::size_t n,
                const Comparer& comparer, bool quiet) {
  const std::size_t batch = 2048;
  const double start = bench::now_seconds();
  for (std::size_t first = 0; first < n; first += batch) {
    const std::size_t count = std::min(batch, n - first);
    std::vector<ModelAnalysis> analyses(count);
    tbb::parallel_for(std::size_t{0}, count, [&](std::size_t j) {
      analyses[j] = synthetic_analysis(collection, first + j, comparer);
    });
    std::vector<NewModel> models;
    for (std::size_t j = 0; j < count; ++j) {
      const std::size_t i = first + j;
      const std::string id = collection.id(i);
      models.push_back(
          {model_record(id, collection.label(i) + "/" + std::to_string(i), id, 0, analyses[j]),
           &analyses[j],
           {}});
    }
    store.insert_models(models, comparer.signature_key());
    if (!quiet && ::isatty(STDERR_FILENO)) {
      std::fprintf(stderr, "\rstore: %zu / %zu models", first + count, n);
    }
  }
  if (!quiet) {
    const double seconds = bench::now_seconds() - start;
    std::fprintf(stderr, "\rstore: %zu synthetic models written in %.0f s (%.0f models/s)\n", n,
                 seconds, static_cast<double>(n) / seconds);
  }
}

void bench_scale(const Options& options) {
  const SimilaritySettings similarity;
  const Comparer comparer(3, similarity);
  const bench::SyntheticCollection collection{bench::SyntheticSettings{}};
  const std::size_t n = options.models;
  const bool temporary = options.db.empty();
  const bool postgres = is_postgres_url(options.db);  // --db postgresql://...: a shared store
  const std::filesystem::path dir =
      temporary || postgres
          ? std::filesystem::temp_directory_path() /
                ("viewpoint-bench-" + std::to_string(n) + "-" + std::to_string(getpid()))
          : std::filesystem::path(options.db).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir);
  const std::string db = temporary ? (dir / "bench.db").string() : options.db;
  const auto precision = std::find(options.server_args.begin(), options.server_args.end(),
                                   "float32") != options.server_args.end()
                             ? CoefficientPrecision::float32
                             : CoefficientPrecision::half;

  // The store, and the same signatures in memory here (as the server will hold them) for the
  // exact answers recall is measured against.
  ModelIndex truth_index(comparer, precision);
  {
    const std::unique_ptr<Store> opened = open_store(db);
    Store& store = *opened;
    const std::size_t held = store.model_count();
    if (held != n) {
      if (held != 0) {
        throw Error(ErrorCode::conflict,
                    db + " holds " + std::to_string(held) + " models, not " + std::to_string(n));
      }
      fill_store(store, collection, n, comparer, options.json);
    }
    prepare_index(store, truth_index, comparer);
  }
  std::uintmax_t stored_bytes = postgres ? 0 : std::filesystem::file_size(db);
  if (!postgres && std::filesystem::exists(db + "-wal")) {
    stored_bytes += std::filesystem::file_size(db + "-wal");
  }

  // The real server on that store.
  std::vector<std::string> args{"--db", db, "--log-level", "warn"};
  args.insert(args.end(), options.server_args.begin(), options.server_args.end());
  const std::string log = (dir / "server.log").string();
  const double started = bench::now_seconds();
  test::ServerProcess server(args, log);
  const double startup = bench::now_seconds() - started;
  // The steady state: a large store's whole-file check (after the start, at the lowest priority)
  // done, unless the queries are to see it running.
  const double checking = bench::now_seconds();
  while (!options.during_check) {
    const auto health = server.get("/healthz");
    if (health.status != 200) {
      throw Error(ErrorCode::internal,
                  "healthz answered " + std::to_string(health.status) + ": " + health.body);
    }
    if (nlohmann::json::parse(health.body).value("integrity_check", "done") == "done") break;
    usleep(500000);
  }
  const double check_seconds = bench::now_seconds() - checking;

  // Queries: stored models spread over the collection, one at a time; three first to warm up.
  std::vector<std::string> ids;
  std::vector<std::size_t> models;
  for (std::size_t q = 0; q < options.queries; ++q) {
    models.push_back((q * (n / options.queries) + q % 7) % n);
    ids.push_back(collection.id(models.back()));
  }
  std::vector<std::vector<std::string>> answers;
  std::vector<double> latencies;
  for (std::size_t q = 0; q < ids.size() + 3; ++q) {
    const std::string& id = ids[q < 3 ? q % ids.size() : q - 3];  // fewer than 3 queries: repeat
    const double t = bench::now_seconds();
    const auto reply = server.get("/api/models/" + id + "/similar?k=10");
    const double seconds = bench::now_seconds() - t;
    if (reply.status != 200) {
      throw Error(ErrorCode::internal,
                  "similar answered " + std::to_string(reply.status) + ": " + reply.body);
    }
    if (q < 3) continue;
    latencies.push_back(seconds);
    std::vector<std::string> found;
    for (const auto& match : nlohmann::json::parse(reply.body)) {
      if (match.at("rotation").size() != 9) throw Error(ErrorCode::internal, "bad rotation");
      found.push_back(match.at("id"));
    }
    answers.push_back(std::move(found));
  }
  // The mission's first test at this scale: a query whose model has a rotated copy in the store
  // finds it first after itself (and at least among its 10).
  std::size_t twins = 0, twin_first = 0, twin_in_10 = 0;
  for (std::size_t q = 0; q < answers.size(); ++q) {
    const auto twin = collection.rotated_twin(models[q]);
    if (!twin || *twin >= n) continue;
    ++twins;
    const std::string twin_id = collection.id(*twin);
    // The query itself (D = 0) comes first; the first other answer should be the copy.
    const auto other = std::find_if(answers[q].begin(), answers[q].end(),
                                    [&](const std::string& id) { return id != ids[q]; });
    twin_first += other != answers[q].end() && *other == twin_id;
    twin_in_10 += std::count(answers[q].begin(), answers[q].end(), twin_id);
  }
  const double rss = process_memory_mib(server.pid(), "VmRSS");
  const double peak = process_memory_mib(server.pid(), "VmHWM");
  server.stop();

  // Recall@10 against the exact 10 best: the multi-step search without a budget (it stops only
  // once the 10th best D is at most every bound left), or every model registered.
  const SimilaritySearch exact(comparer, SearchBudget{}, truth_index);
  constexpr auto unlimited = std::numeric_limits<std::size_t>::max();
  double recall = 0, truth_seconds = 0;
  const std::size_t recall_queries = std::min(options.recall_queries, ids.size());
  std::size_t registered = 0;
  for (std::size_t q = 0; q < recall_queries; ++q) {
    const double t = bench::now_seconds();
    SearchReport report;
    const auto query = exact.stored(ids[q]);
    const auto truth = options.exhaustive_truth
                           ? exact.search(*query, 10, true)
                           : exact.search(*query, 10, SearchBudget{unlimited, unlimited}, &report);
    truth_seconds += bench::now_seconds() - t;
    registered += report.registered;
    std::size_t hits = 0;
    for (const auto& m : truth) hits += std::count(answers[q].begin(), answers[q].end(), m.id);
    recall += static_cast<double>(hits) / static_cast<double>(truth.size());
  }
  recall /= static_cast<double>(std::max<std::size_t>(recall_queries, 1));

  const double p50 = 1000 * bench::percentile(latencies, 0.5),
               p99 = 1000 * bench::percentile(latencies, 0.99);
  if (!options.json) {
    std::printf(
        "scale    models=%zu: similar?k=10 over HTTP p50 %.1f ms, p99 %.1f ms (%zu queries); "
        "recall@10 %.3f (%zu queries, exact answers %.1f s and %zu registrations each); start-up "
        "%.1f s (then the background check %s %.1f s); server RSS %.0f MiB (peak %.0f MiB); store "
        "%.1f GiB; rotated copy found first after the query %zu of %zu, among the 10 %zu\n",
        n, p50, p99, latencies.size(), recall, recall_queries,
        truth_seconds / static_cast<double>(std::max<std::size_t>(recall_queries, 1)),
        registered / std::max<std::size_t>(recall_queries, 1), startup,
        options.during_check ? "running through the queries, not waited for:" : "waited for",
        check_seconds, rss, peak, static_cast<double>(stored_bytes) / (1 << 30), twin_first, twins,
        twin_in_10);
  }
  if (temporary) std::filesystem::remove_all(dir);
  if (options.json) {
    std::printf("%s\n", nlohmann::json{{"models", n},
                                       {"p50_ms", p50},
                                       {"p99_ms", p99},
                                       {"recall_at_10", recall},
                                       {"startup_s", startup},
                                       {"rss_mib", rss}}
                            .dump()
                            .c_str());
  }
}

// The mean over pairs of the prefilter's lower bound of D (its features' distance,
// index/feature_distance.h) against D: how much of D the band norms account for.
double feature_bound_share(const Comparer& comparer, const std::vector<HarmonicSignature>& s,
                           const bench::Matrix& d) {
  std::vector<std::vector<float>> features;
  for (const auto& x : s) features.push_back(comparer.features(x));
  double share = 0;
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = 0; j < s.size(); ++j) {
      if (i == j || d[i][j] <= 0) continue;
      share += server::block_distance(features[i].data(), features[j].data(), features[i].size(),
                                      comparer.feature_block()) /
               d[i][j];
      ++pairs;
    }
  }
  return pairs ? share / static_cast<double>(pairs) : 0;
}

// How hard the nearest neighbours of a collection are to find (collection_figures.h).
void print_hardness(const bench::Matrix& d, const std::vector<std::string>& labels) {
  const bench::NeighbourHardness five = bench::neighbour_hardness(d, 5);
  const bench::NeighbourHardness ten = bench::neighbour_hardness(d, 10);
  const bench::NeighbourHardness apart = bench::neighbour_hardness(d, 5, &labels);
  std::printf(
      "  nearest 5 / 10: intrinsic dimension %.1f / %.1f, relative contrast %.3f / %.3f; "
      "nearest 5 of other classes: %.1f, %.3f\n",
      five.dimension, ten.dimension, five.contrast, ten.contrast, apart.dimension, apart.contrast);
}

// The synthetic collection's separation (mean D within a class against between classes) next to a
// real labelled set's, and the deformation that would match it.
void calibrate(const Options& options) {
  const ChannelSettings channel;
  const Comparer comparer(3, SimilaritySettings{});
  std::optional<bench::Separation> real;
  std::optional<std::filesystem::path> dir, cache;
  if (!options.calibration_set.empty()) dir = options.calibration_set[0];
  if (options.calibration_set.size() > 1) cache = options.calibration_set[1];
  if (!dir) dir = bench::shared_data("furniture");
  if (dir) {
    const bench::LabelledSet set = bench::read_labelled_set(*dir);
    std::vector<HarmonicSignature> signatures;
    for (const auto& d : bench::descriptors_of(set, channel, cache)) {
      signatures.push_back(comparer.signature(d));
    }
    const bench::Matrix d = bench::distance_matrix(comparer, signatures);
    real = bench::separation(d, set.labels);
    std::printf(
        "real %s (%zu models): within %.2f, between %.2f, ratio %.3f, nearest %.3f; features' "
        "bound %.3f of D\n",
        set.name.c_str(), signatures.size(), real->within, real->between, real->ratio(),
        real->nearest, feature_bound_share(comparer, signatures, d));
    for (const std::string& line : bench::band_spectrum(signatures)) {
      std::printf("  band energy of %s\n", line.c_str());
    }
    print_hardness(d, set.labels);
  }
  // 10 classes of 12, copies off (they are not what a class's spread is about).
  bench::SyntheticSettings base;
  if (const char* v = std::getenv("VP_SPREAD")) base.spectrum_spread = std::atof(v);
  auto measure = [&](double deformation, bool print) {
    bench::SyntheticSettings s = base;
    s.deformation = deformation;
    s.class_size = 12;
    s.copy_every = 0;
    const bench::SyntheticCollection collection(s);
    std::vector<HarmonicSignature> signatures;
    std::vector<std::string> labels;
    for (std::size_t i = 0; i < 120; ++i) {
      signatures.push_back(comparer.signature(collection.descriptor(i, comparer.compared_kinds())));
      labels.push_back(collection.label(i));
    }
    const bench::Matrix d = bench::distance_matrix(comparer, signatures);
    const bench::Separation apart = bench::separation(d, labels);
    std::printf(
        "synthetic deformation %.3f: within %.2f, between %.2f, ratio %.3f, nearest %.3f; "
        "features' bound %.3f of D\n",
        deformation, apart.within, apart.between, apart.ratio(), apart.nearest,
        feature_bound_share(comparer, signatures, d));
    if (print) {
      for (const std::string& line : bench::band_spectrum(signatures)) {
        std::printf("  band energy of %s\n", line.c_str());
      }
    }
    print_hardness(d, labels);
    return apart.ratio();
  };
  measure(base.deformation, true);
  if (!real) return;
  // The ratio grows with the deformation: bisect for the real one.
  double low = 0.05, high = 3.0;
  for (int step = 0; step < 7; ++step) {
    const double middle = 0.5 * (low + high);
    (measure(middle, false) < real->ratio() ? low : high) = middle;
  }
  std::printf("deformation matching %s: %.3f\n", dir->filename().c_str(), 0.5 * (low + high));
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

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw Error(ErrorCode::invalid_argument, a + " needs a value");
      return argv[++i];
    };
    if (a == "--models") {
      o.models = std::stoul(next());
    } else if (a == "--queries") {
      o.queries = std::stoul(next());
    } else if (a == "--recall-queries") {
      o.recall_queries = std::stoul(next());
    } else if (a == "--db") {
      o.db = next();
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--truth") {
      const std::string truth = next();
      if (truth != "exhaustive" && truth != "bounded") {
        throw Error(ErrorCode::invalid_argument, "--truth must be exhaustive or bounded");
      }
      o.exhaustive_truth = truth == "exhaustive";
    } else if (a == "--during-check") {
      o.during_check = true;
    } else if (a == "--no-ingest") {
      o.ingest = false;
    } else if (a == "--server-arg") {
      o.server_args.push_back(next());
    } else if (a == "--calibrate") {
      o.calibrate = true;
      while (i + 1 < argc && argv[i + 1][0] != '-') o.calibration_set.push_back(argv[++i]);
    } else {
      throw Error(ErrorCode::invalid_argument, "unknown option " + a);
    }
  }
  if (o.models == 0 || o.queries == 0) {
    throw Error(ErrorCode::invalid_argument, "--models and --queries must be at least 1");
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // figures appear as they are measured
  try {
    const Options options = parse(argc, argv);
    if (options.calibrate) {
      calibrate(options);
      return 0;
    }
    if (options.ingest && !options.json) {
      IngestSettings small;
      small.channel.viewpoints = 162;
      small.channel.visibility.width = 160;
      small.channel.visibility.height = 120;
      bench_ingestion("162 viewpoints 160x120", small);
      bench_ingestion("642 viewpoints 640x480 (defaults)", IngestSettings{});
    }
    bench_scale(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_server: %s\n", e.what());
    return 1;
  }
  return 0;
}

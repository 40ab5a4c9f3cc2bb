// viewpoint eval DIR: retrieval scores (Princeton Shape Benchmark definitions) of the VMI, saliency
// and combined dissimilarities on a labelled folder, one subfolder per class.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <set>

#include "command.h"
#include "common/error.h"
#include "render/png.h"
#include "report/dissimilarity_map.h"
#include "report/precision_recall_plot.h"
#include "similarity/retrieval_metrics.h"
#include "similarity_cli.h"

namespace vp::cli {

namespace {

bool is_mesh_file(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  for (const char* known : {".obj", ".off", ".ply", ".stl", ".gltf", ".glb"}) {
    if (ext == known) return true;
  }
  return false;
}

struct LabelledFiles {
  std::vector<std::filesystem::path> paths;
  std::vector<std::string> labels;
};

// Every mesh file under each class folder (any depth), sorted, so runs are reproducible.
LabelledFiles labelled_files(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) {
    throw Error(ErrorCode::bad_input, dir.string() + " is not a directory");
  }
  std::vector<std::filesystem::path> classes;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_directory()) classes.push_back(entry.path());
  }
  std::sort(classes.begin(), classes.end());
  LabelledFiles out;
  for (const auto& c : classes) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(c)) {
      if (entry.is_regular_file() && is_mesh_file(entry.path())) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (auto& f : files) {
      out.paths.push_back(f);
      out.labels.push_back(c.filename().string());
    }
  }
  if (out.paths.size() < 2) {
    throw Error(ErrorCode::bad_input,
                dir.string() + " holds fewer than two meshes in class folders");
  }
  return out;
}

nlohmann::json scores_json(const RetrievalScores& s) {
  return {{"NN", 100 * s.nearest_neighbor},
          {"FT", 100 * s.first_tier},
          {"ST", 100 * s.second_tier},
          {"E", 100 * s.e_measure},
          {"DCG", 100 * s.dcg}};
}

nlohmann::json curve_json(const std::vector<PrecisionRecallPoint>& curve) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : curve) points.push_back({p.recall, p.precision});
  return points;
}

int run(const std::vector<std::string>& raw) {
  auto value_options = similarity_value_options();
  value_options.insert("plot");
  const Arguments args(raw, value_options, similarity_switches());
  args.expect_positional(1, 1);
  const SimilaritySettings settings = similarity_settings_from(args);
  const LabelledFiles files = labelled_files(args.positional()[0]);
  const auto descriptors = descriptors_of_files(files.paths, args);
  const Comparer comparer(sphere_level_of(args), settings);
  const DissimilarityMatrices m =
      dissimilarity_matrices(comparer, descriptors, 0, terminal_progress("registration"));

  const struct {
    const char* name;
    const char* legend;
    const DistanceMatrix& d;
    Rgb8 color;
  } rows[] = {{"vmi", "VMI", m.d_vmi, {40, 90, 220}},
              {"saliency", "saliency", m.d_saliency, {30, 160, 60}},
              {"combined", "combined", m.d, {220, 40, 40}}};
  nlohmann::json scores, curves;
  std::vector<PrecisionRecallSeries> series;
  for (const auto& row : rows) {
    const RetrievalScores s = retrieval_scores(row.d, files.labels);
    const auto curve = precision_recall_curve(row.d, files.labels);
    scores[row.name] = scores_json(s);
    curves[row.name] = curve_json(curve);
    series.push_back({curve, row.color, row.legend});
  }
  if (const auto plot = args.value("plot")) write_png(precision_recall_plot(series), *plot);

  if (args.has("json")) {
    print_json({{"models", files.paths.size()},
                {"classes", std::set<std::string>(files.labels.begin(), files.labels.end()).size()},
                {"scores", scores},
                {"precision_recall", curves},
                {"settings", settings_json(channel_settings_from(args))},
                {"similarity", similarity_settings_json(settings)}});
    return 0;
  }
  std::printf("%zu models; scores in percent (normalization %s)\n", files.paths.size(),
              to_string(settings.normalization));
  std::printf("%-10s %6s %6s %6s %6s %6s\n", "", "NN", "FT", "ST", "E", "DCG");
  for (const auto& row : rows) {
    const auto& s = scores[row.name];
    std::printf("%-10s %6.1f %6.1f %6.1f %6.1f %6.1f\n", row.name, s["NN"].get<double>(),
                s["FT"].get<double>(), s["ST"].get<double>(), s["E"].get<double>(),
                s["DCG"].get<double>());
  }
  return 0;
}

}  // namespace

extern const Command eval_command{
    "eval",
    "eval DIR [--cache FILE] [--plot pr.png] [--search thesis|so3] "
    "[--normalization sphere_zscore] [--viewpoints 642] [--resolution 640x480] [--json]",
    "retrieval scores (NN, FT, ST, E, DCG) of the VMI, saliency and combined descriptors", run};

}  // namespace vp::cli

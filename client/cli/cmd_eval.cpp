// viewpoint eval DIR: retrieval scores (Princeton Shape Benchmark definitions) of every sphere
// alone and of the combined dissimilarity on a labelled folder, one subfolder per class; with
// --folds, the combination's weights chosen by cross-validation and scored on held-out folds.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <set>

#include "command.h"
#include "common/error.h"
#include "render/png.h"
#include "report/dissimilarity_map.h"
#include "report/precision_recall_plot.h"
#include "similarity/cross_validation.h"
#include "similarity/retrieval_metrics.h"
#include "similarity/shape_distribution.h"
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

nlohmann::json weights_json(std::span<const SphereWeight> weights) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& w : weights) {
    if (w.weight > 0) j[sphere_name(w.kind)] = w.weight;
  }
  return j;
}

// One sphere alone, each on its own rotation: the settings of `base` with every sphere weighted
// (a comparison then reports every sphere's own registered distance).
SimilaritySettings each_sphere_alone(SimilaritySettings base) {
  base.weights.clear();
  for (SphereKind kind : all_sphere_kinds) base.weights.push_back({kind, 1, 1});
  base.shared_rotation = false;
  if (base.normalization == ScaleNormalization::collection_mean) {
    base.normalization = ScaleNormalization::sphere_zscore;  // one sphere needs no common scale
  }
  return base;
}

std::vector<SphereKind> cv_spheres(const Arguments& args, const SimilaritySettings& settings) {
  std::vector<SphereKind> kinds;
  if (const auto text = args.value("cv-spheres")) {
    std::size_t start = 0;
    while (start <= text->size()) {
      const std::size_t end = std::min(text->find(',', start), text->size());
      const std::string name = text->substr(start, end - start);
      const auto kind = sphere_kind_from_name(name);
      if (!kind)
        throw UsageError("--cv-spheres: unknown sphere '" + name + "' (known: " + sphere_names() +
                         ")");
      if (std::find(kinds.begin(), kinds.end(), *kind) != kinds.end()) {
        throw UsageError("--cv-spheres: " + name + " appears twice");
      }
      kinds.push_back(*kind);
      start = end + 1;
    }
  } else {
    for (const auto& w : settings.weights) {
      if (w.weight > 0) kinds.push_back(w.kind);
    }
  }
  return kinds;
}

nlohmann::json fold_summary_json(const CrossValidation& cv) {
  return {{"mean", scores_json(cv.mean)}, {"spread", scores_json(cv.spread)}};
}

int run(const std::vector<std::string>& raw) {
  auto value_options = similarity_value_options();
  for (const char* o : {"plot", "folds", "fold-by", "cv-spheres", "weight-step", "seed"}) {
    value_options.insert(o);
  }
  auto switches = similarity_switches();
  switches.insert("baseline");
  const Arguments args(raw, value_options, switches);
  args.expect_positional(1, 1);
  const SimilaritySettings settings = similarity_settings_from(args);
  const int folds = static_cast<int>(args.integer_or("folds", 0, 2, 100));
  const std::string fold_by_name = args.value_or("fold-by", "model");
  if (fold_by_name != "model" && fold_by_name != "class") {
    throw UsageError("--fold-by must be model or class, got '" + fold_by_name + "'");
  }
  const double weight_step = args.number_or("weight-step", 0.25, 0.01, 1);
  const auto seed = static_cast<unsigned>(args.integer_or("seed", 1, 0, 1 << 30));
  const std::vector<SphereKind> tuned = cv_spheres(args, settings);
  const int level = sphere_level_of(args);
  const Comparer comparer(level, settings);  // usage errors before any work
  const Comparer alone(level, each_sphere_alone(settings));
  const LabelledFiles files = labelled_files(args.positional()[0]);
  const auto descriptors = descriptors_of_files(files.paths, args);

  const DissimilarityMatrices single =
      dissimilarity_matrices(alone, descriptors, 0, terminal_progress("single spheres"));
  // With each sphere on its own rotation the combination is the weighted sum of the single
  // spheres' distances, computed once already; a shared rotation is registered again.
  const bool recombine =
      !settings.shared_rotation && settings.normalization != ScaleNormalization::collection_mean;
  DissimilarityMatrices m;
  if (recombine) {
    m.d = combine_distances(single, settings.weights, false);
  } else {
    m = dissimilarity_matrices(comparer, descriptors, 0, terminal_progress("registration"));
  }

  struct Row {
    std::string name;
    const DistanceMatrix* d;
    Rgb8 color;
  };
  static constexpr Rgb8 palette[] = {{40, 90, 220},  {30, 160, 60},  {230, 150, 20},
                                     {150, 60, 200}, {20, 170, 190}, {120, 120, 120},
                                     {200, 90, 150}};
  std::vector<Row> rows;
  for (std::size_t k = 0; k < all_sphere_kinds.size(); ++k) {
    rows.push_back(
        {sphere_name(all_sphere_kinds[k]), &single.sphere(all_sphere_kinds[k]), palette[k]});
  }
  rows.push_back({"combined", &m.d, {220, 40, 40}});
  // The baseline to beat: the D2 shape distribution of the same meshes.
  DistanceMatrix d2;
  if (args.has("baseline")) {
    std::vector<std::vector<double>> histograms;
    for (const auto& path : files.paths) {
      histograms.push_back(shape_distribution(prepare_mesh(path, args).normalized));
    }
    d2.assign(histograms.size(), std::vector<double>(histograms.size(), 0.0));
    for (std::size_t i = 0; i < histograms.size(); ++i) {
      for (std::size_t j = 0; j < histograms.size(); ++j) {
        d2[i][j] = shape_distribution_distance(histograms[i], histograms[j]);
      }
    }
    rows.push_back({"d2", &d2, {0, 0, 0}});
  }
  nlohmann::json scores, curves;
  std::vector<PrecisionRecallSeries> series;
  for (const auto& row : rows) {
    const RetrievalScores s = retrieval_scores(*row.d, files.labels);
    const auto curve = precision_recall_curve(*row.d, files.labels);
    scores[row.name] = scores_json(s);
    curves[row.name] = curve_json(curve);
    series.push_back({curve, row.color, row.name});
  }
  if (const auto plot = args.value("plot")) write_png(precision_recall_plot(series), *plot);

  nlohmann::json cross_validation;
  if (folds > 0) {
    const FoldBy by = fold_by_name == "class" ? FoldBy::label : FoldBy::model;
    const std::vector<int> fold_of = assign_folds(files.labels, folds, by, seed);
    const auto grid = weight_grid(tuned, weight_step);
    // Each candidate weighting's matrix: recombined exactly when each sphere has its own
    // rotation, registered again when they share one (the rotation depends on the weights).
    std::vector<DistanceMatrix> candidates;
    for (std::size_t c = 0; c < grid.size(); ++c) {
      if (!settings.shared_rotation) {
        candidates.push_back(combine_distances(single, grid[c], false));
        continue;
      }
      SimilaritySettings candidate = settings;
      candidate.weights = grid[c];
      const std::string label =
          "candidate " + std::to_string(c + 1) + "/" + std::to_string(grid.size());
      candidates.push_back(dissimilarity_matrices(Comparer(level, candidate), descriptors, 0,
                                                  terminal_progress(label))
                               .d);
    }
    const CrossValidation cv = cross_validate(candidates, files.labels, fold_of);
    nlohmann::json chosen = nlohmann::json::array();
    for (const auto& f : cv.folds) chosen.push_back(weights_json(grid[f.chosen]));
    std::size_t best_all = 0;
    double best_score = -1;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const double score = mean_score(retrieval_scores(candidates[c], files.labels));
      if (score > best_score) best_score = score, best_all = c;
    }
    nlohmann::json per_descriptor;
    for (const auto& row : rows)
      per_descriptor[row.name] = fold_summary_json(fold_scores(*row.d, files.labels, fold_of));
    cross_validation = {{"folds", folds},
                        {"by", fold_by_name},
                        {"seed", seed},
                        {"criterion", "mean of NN, FT, ST, E and DCG on the other folds' queries"},
                        {"weight_step", weight_step},
                        {"candidates", grid.size()},
                        {"fused", fold_summary_json(cv)},
                        {"chosen", chosen},
                        {"chosen_on_all", weights_json(grid[best_all])},
                        {"fixed", per_descriptor}};
    nlohmann::json names = nlohmann::json::array();
    for (SphereKind k : tuned) names.push_back(sphere_name(k));
    cross_validation["spheres"] = names;
  }

  if (args.has("json")) {
    nlohmann::json out = {
        {"models", files.paths.size()},
        {"classes", std::set<std::string>(files.labels.begin(), files.labels.end()).size()},
        {"scores", scores},
        {"precision_recall", curves},
        {"settings", settings_json(channel_settings_from(args))},
        {"similarity", similarity_settings_json(settings)}};
    if (folds > 0) out["cross_validation"] = cross_validation;
    print_json(out);
    return 0;
  }
  std::printf("%zu models; scores in percent (combined: %s, normalization %s)\n",
              files.paths.size(), sphere_weights_text(settings.weights).c_str(),
              to_string(settings.normalization));
  std::printf("%-12s %6s %6s %6s %6s %6s\n", "", "NN", "FT", "ST", "E", "DCG");
  auto print_row = [](const std::string& name, const nlohmann::json& s) {
    std::printf("%-12s %6.1f %6.1f %6.1f %6.1f %6.1f\n", name.c_str(), s["NN"].get<double>(),
                s["FT"].get<double>(), s["ST"].get<double>(), s["E"].get<double>(),
                s["DCG"].get<double>());
  };
  for (const auto& row : rows) print_row(row.name, scores[row.name]);
  if (folds > 0) {
    std::printf("cross-validated (%d folds by %s; mean over held-out folds):\n", folds,
                fold_by_name.c_str());
    print_row("fused (cv)", cross_validation["fused"]["mean"]);
    for (const auto& row : rows) print_row(row.name, cross_validation["fixed"][row.name]["mean"]);
    std::printf("weights chosen on all models: %s\n",
                cross_validation["chosen_on_all"].dump().c_str());
  }
  return 0;
}

}  // namespace

extern const Command eval_command{
    "eval",
    "eval DIR [--cache FILE] [--plot pr.png] [--baseline] [--folds K [--fold-by model|class] "
    "[--cv-spheres vmi,saliency,...] [--weight-step 0.25] [--seed 1]] [--search so3|thesis] "
    "[--weights vmi:0.5,...] [--normalization sphere_zscore] [--viewpoints 642] "
    "[--resolution 640x480] [--json]",
    "retrieval scores (NN, FT, ST, E, DCG) of every sphere alone and of the combined descriptor, "
    "optionally with its weights chosen by cross-validation",
    run};

}  // namespace vp::cli

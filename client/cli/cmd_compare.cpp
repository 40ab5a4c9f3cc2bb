// viewpoint compare A B: registered dissimilarity of two meshes (thesis 7.1-7.3).
#include <cstdio>

#include "command.h"
#include "similarity_cli.h"

namespace vp::cli {

namespace {

int run(const std::vector<std::string>& raw) {
  const Arguments args(raw, similarity_value_options(), similarity_switches());
  args.expect_positional(2, 2);
  const SimilaritySettings settings = similarity_settings_from(args);
  if (settings.normalization == ScaleNormalization::collection_mean) {
    throw UsageError("--normalization collection_mean needs a collection (use map or eval)");
  }
  const auto descriptors = descriptors_of_files({args.positional()[0], args.positional()[1]}, args);
  const Comparer comparer(sphere_level_of(args), settings);
  const Dissimilarity r = comparer.compare(descriptors[0], descriptors[1]);
  if (args.has("json")) {
    print_json({{"d", r.d},
                {"d_vmi", r.d_vmi},
                {"d_saliency", r.d_saliency},
                {"rotation",
                 {{"vmi", rotation_json(r.vmi, settings)},
                  {"saliency", rotation_json(r.saliency, settings)}}},
                {"settings", settings_json(channel_settings_from(args))},
                {"similarity", similarity_settings_json(settings)}});
    return 0;
  }
  std::printf("D = %.6g  (D_VMI %.6g, D_saliency %.6g; alpha %.2f, normalization %s)\n", r.d,
              r.d_vmi, r.d_saliency, settings.alpha, to_string(settings.normalization));
  return 0;
}

}  // namespace

extern const Command compare_command{
    "compare",
    "compare A B [--search thesis|so3] [--interpolation nearest|barycentric] [--mirror] "
    "[--shared-rotation] [--alpha 0.5] [--normalization sphere_zscore] [--cache FILE] "
    "[--viewpoints 642] [--resolution 640x480] [--json]",
    "dissimilarity of two meshes by registration of their VMI and saliency spheres", run};

}  // namespace vp::cli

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
  const Comparer comparer(sphere_level_of(args), settings);  // usage errors before any work
  const auto descriptors = descriptors_of_files({args.positional()[0], args.positional()[1]}, args);
  const Dissimilarity r = comparer.compare(descriptors[0], descriptors[1]);
  if (args.has("json")) {
    nlohmann::json spheres = nlohmann::json::object(), rotations = nlohmann::json::object();
    for (const SphereDistance& s : r.spheres) {
      spheres[sphere_name(s.kind)] = s.distance;
      rotations[sphere_name(s.kind)] = rotation_json(s.registration, settings);
    }
    nlohmann::json out = {{"d", r.d},
                          {"d_vmi", r.d_vmi},
                          {"d_saliency", r.d_saliency},
                          {"spheres", spheres},
                          {"rotation", rotation_json({r.d, r.rotation, r.nearest}, settings)},
                          {"settings", settings_json(channel_settings_from(args))},
                          {"similarity", similarity_settings_json(settings)}};
    if (!settings.shared_rotation) out["rotations"] = rotations;
    print_json(out);
    return 0;
  }
  std::printf("D = %.6g  (D_VMI %.6g, D_saliency %.6g; weights %s, normalization %s)\n", r.d,
              r.d_vmi, r.d_saliency, sphere_weights_text(settings.weights).c_str(),
              to_string(settings.normalization));
  return 0;
}

}  // namespace

extern const Command compare_command{
    "compare",
    "compare A B [--search so3|thesis] [--bands L] [--rotation shared|each] [--mirror] "
    "[--weights vmi:0.5,saliency:0.5 | --alpha A] [--normalization sphere_zscore] "
    "[--step 5] [--interpolation nearest|barycentric] [--cache FILE] [--viewpoints 642] "
    "[--resolution 640x480] [--json]",
    "dissimilarity of two meshes by registration of their spheres (VMI, saliency, ...)", run};

}  // namespace vp::cli

#include "pipeline/settings_vocabulary.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <vector>

#include "common/error.h"
#include "similarity/scale_normalization.h"
#include "similarity/sphere_weights.h"
#include "similarity/spherical_harmonic_fit.h"
#include "sphere/viewpoint_sphere.h"

namespace vp {

namespace {

namespace limits = setting_limits;

[[noreturn]] void refuse(std::string_view name, std::string_view value, const std::string& why) {
  std::string message = "--";
  message += name;
  message += " '";
  message += value;
  message += "': ";
  message += why;
  throw Error(ErrorCode::invalid_argument, message);
}

long long integer(std::string_view name, std::string_view text, long long min, long long max) {
  long long value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) refuse(name, text, "not an integer");
  if (value < min || value > max) {
    refuse(name, text,
           std::string("must be within ") + std::to_string(min) + std::string("..") +
               std::to_string(max));
  }
  return value;
}

double number(std::string_view name, std::string_view text, double min, double max) {
  const std::string copy(text);
  char* end = nullptr;
  const double value = std::strtod(copy.c_str(), &end);
  if (copy.empty() || *end != '\0' || !std::isfinite(value)) refuse(name, text, "not a number");
  if (value < min || value > max) refuse(name, text, "out of range");
  return value;
}

// One of `choices` (the first is the default unless told otherwise), as its index.
std::size_t choice(std::string_view name, std::string_view text,
                   std::initializer_list<const char*> choices) {
  std::size_t i = 0;
  for (const char* c : choices) {
    if (text == c) return i;
    ++i;
  }
  std::string list;
  i = 0;
  for (const char* c : choices) {
    list += i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ";
    list += c;
    ++i;
  }
  refuse(name, text, "must be " + list);
}

std::string viewpoint_counts() {
  std::string list;
  for (int level = 0; level <= limits::max_sphere_level; ++level) {
    list += level == 0 ? "" : level == limits::max_sphere_level ? " or " : ", ";
    list += std::to_string(viewpoint_count_for_level(level));
  }
  return list;
}

using Apply = std::function<void(AnalysisSettings&, std::string_view)>;
using Range = std::function<std::string()>;

struct Entry {
  SettingSpec spec;
  Apply apply;
  Range range;
};

const std::vector<Entry>& entries() {
  using S = AnalysisSettings&;
  using V = std::string_view;
  static const std::vector<Entry> table{
      {{"viewpoints", "N", "viewpoints on the sphere (icosphere levels 0-4)", SettingGroup::channel,
        true},
       [](S s, V v) {
         const long long n =
             integer("viewpoints", v, 12, viewpoint_count_for_level(limits::max_sphere_level));
         for (int level = 0; level <= limits::max_sphere_level; ++level) {
           if (static_cast<long long>(viewpoint_count_for_level(level)) == n) {
             s.channel.viewpoints = static_cast<std::size_t>(n);
             return;
           }
         }
         refuse("viewpoints", v, std::string("must be ") + viewpoint_counts());
       },
       [] {
         return viewpoint_counts() + std::string(" (default ") +
                std::to_string(ChannelSettings{}.viewpoints) + ")";
       }},
      {{"resolution", "WxH", "image estimator resolution", SettingGroup::channel, true},
       [](S s, V v) {
         const auto x = v.find('x');
         if (x == V::npos) refuse("resolution", v, "expected WxH, e.g. 640x480");
         s.channel.visibility.width = static_cast<int>(
             integer("resolution", v.substr(0, x), limits::min_resolution, limits::max_resolution));
         s.channel.visibility.height = static_cast<int>(integer(
             "resolution", v.substr(x + 1), limits::min_resolution, limits::max_resolution));
       },
       [] {
         const VisibilitySettings d;
         return std::string("sides ") + std::to_string(limits::min_resolution) + ".." +
                std::to_string(limits::max_resolution) + std::string(" (default ") +
                std::to_string(d.width) + std::string("x") + std::to_string(d.height) + ")";
       }},
      {{"input", "area|uniform", "p(V): the object's projected area, or 1/N", SettingGroup::channel,
        true},
       [](S s, V v) {
         s.channel.input = choice("input", v, {"area", "uniform"}) == 0
                               ? InputDistribution::area
                               : InputDistribution::uniform;
       },
       [] { return std::string("area or uniform (default area)"); }},
      {{"estimator", "image|object", "projected areas from pixels, or exact solid angles",
        SettingGroup::channel, true},
       [](S s, V v) {
         s.channel.visibility.estimator = choice("estimator", v, {"image", "object"}) == 0
                                              ? Estimator::image
                                              : Estimator::object;
       },
       [] { return std::string("image or object (default image)"); }},
      {{"samples", "K", "object estimator: occlusion samples per triangle", SettingGroup::channel,
        true},
       [](S s, V v) {
         s.channel.visibility.object_samples =
             static_cast<int>(integer("samples", v, limits::min_samples, limits::max_samples));
       },
       [] {
         return std::to_string(limits::min_samples) + std::string("..") +
                std::to_string(limits::max_samples) + std::string(" (default ") +
                std::to_string(VisibilitySettings{}.object_samples) + ")";
       }},
      {{"max-triangles", "N", "larger meshes are refused", SettingGroup::load, true},
       [](S s, V v) {
         s.load.max_triangles = static_cast<std::size_t>(
             integer("max-triangles", v, limits::min_triangles, limits::max_triangles));
       },
       [] {
         return std::to_string(limits::min_triangles) + ".." +
                std::to_string(limits::max_triangles) + " (default " +
                std::to_string(LoadOptions{}.max_triangles) + ")";
       }},
      {{"search", "so3|thesis", "rotations registered: all of SO(3), or the thesis grid",
        SettingGroup::similarity, false},
       [](S s, V v) {
         s.similarity.registration.search = choice("search", v, {"so3", "thesis"}) == 0
                                                ? RotationSearch::so3
                                                : RotationSearch::thesis_grid;
       },
       [] { return std::string("so3 or thesis (default so3)"); }},
      {{"bands", "L", "spherical-harmonic bands of the SO(3) registration",
        SettingGroup::similarity, true},
       [](S s, V v) {
         s.similarity.bands = static_cast<int>(integer("bands", v, limits::min_bands, 64));
       },
       [] {
         const std::size_t n = ChannelSettings{}.viewpoints;
         return std::to_string(limits::min_bands) + std::string("..") +
                std::to_string(max_fitted_band(n)) + std::string(" at ") + std::to_string(n) +
                " viewpoints, (L+1)^2 <= N/2 (default " +
                std::to_string(default_harmonic_bands(level_for_viewpoint_count(n))) + ")";
       }},
      {{"weights", "NAME:W,...", "the descriptor's spheres and their weights",
        SettingGroup::similarity, true},
       [](S s, V v) {
         try {
           s.similarity.weights = parse_sphere_weights(std::string(v));
         } catch (const Error& e) {
           refuse("weights", v, e.what());
         }
       },
       [] {
         return std::string("names ") + sphere_names() + ", weights >= 0 (default " +
                sphere_weights_text(default_sphere_weights()) + ")";
       }},
      {{"alpha", "A", "the thesis's combination: A D_VMI + (1 - A) D_saliency",
        SettingGroup::similarity, true},
       [](S s, V v) { s.similarity.weights = thesis_weights(number("alpha", v, 0, 1)); },
       [] { return std::string("0..1 (instead of --weights)"); }},
      {{"normalization", "NAME", "how the spheres are put on one scale", SettingGroup::similarity,
        true},
       [](S s, V v) {
         const auto known = scale_normalization_from_name(v);
         if (!known) {
           refuse("normalization", v,
                  "must be none, sphere_mean, sphere_zscore or collection_mean");
         }
         s.similarity.normalization = *known;
       },
       [] {
         return std::string("none, sphere_mean, sphere_zscore or collection_mean (default ") +
                to_string(SimilaritySettings{}.normalization) + ")";
       }},
      {{"rotation", "shared|each", "one rotation for every sphere, or each its own",
        SettingGroup::similarity, true},
       [](S s, V v) {
         s.similarity.shared_rotation = choice("rotation", v, {"shared", "each"}) == 0;
       },
       [] { return std::string("shared or each (default each)"); }},
      {{"shared-rotation", nullptr, "the same as --rotation shared", SettingGroup::similarity,
        false},
       [](S s, V) { s.similarity.shared_rotation = true; },
       [] { return std::string(); }},
      {{"mirror", nullptr, "also match mirror images", SettingGroup::similarity, true},
       [](S s, V) { s.similarity.registration.mirror = true; },
       [] { return std::string(); }},
      {{"step", "DEG", "the thesis grid's step", SettingGroup::similarity, false},
       [](S s, V v) {
         s.similarity.registration.step_degrees =
             number("step", v, limits::min_step, limits::max_step);
       },
       [] {
         char text[64];
         std::snprintf(text, sizeof text, "%g..%g degrees (default %g)", limits::min_step,
                       limits::max_step, RegistrationSettings{}.step_degrees);
         return std::string(text);
       }},
      {{"interpolation", "nearest|barycentric", "the thesis grid's sphere lookups",
        SettingGroup::similarity, false},
       [](S s, V v) {
         s.similarity.registration.interpolation =
             choice("interpolation", v, {"nearest", "barycentric"}) == 0
                 ? Interpolation::nearest
                 : Interpolation::barycentric;
       },
       [] { return std::string("nearest or barycentric (default nearest)"); }},
  };
  return table;
}

const Entry* find_entry(std::string_view name) {
  for (const Entry& e : entries()) {
    if (name == e.spec.name) return &e;
  }
  return nullptr;
}

}  // namespace

std::span<const SettingSpec> shared_settings() {
  static const std::vector<SettingSpec> specs = [] {
    std::vector<SettingSpec> out;
    for (const Entry& e : entries()) out.push_back(e.spec);
    return out;
  }();
  return specs;
}

const SettingSpec* find_setting(std::string_view name) {
  const Entry* e = find_entry(name);
  return e ? &e->spec : nullptr;
}

namespace {

std::set<std::string> names_of(std::initializer_list<SettingGroup> groups, bool values) {
  std::set<std::string> names;
  for (const SettingSpec& s : shared_settings()) {
    if ((s.value != nullptr) == values &&
        std::find(groups.begin(), groups.end(), s.group) != groups.end()) {
      names.insert(s.name);
    }
  }
  return names;
}

}  // namespace

std::set<std::string> setting_value_names(std::initializer_list<SettingGroup> groups) {
  return names_of(groups, true);
}

std::set<std::string> setting_switch_names(std::initializer_list<SettingGroup> groups) {
  return names_of(groups, false);
}

void apply_setting(AnalysisSettings& settings, std::string_view name, std::string_view value) {
  const Entry* e = find_entry(name);
  if (!e)
    throw Error(ErrorCode::invalid_argument, std::string("unknown option --") + std::string(name));
  e->apply(settings, value);
  settings.given.insert(std::string(name));
}

void finish_settings(AnalysisSettings& s) {
  auto given = [&](const char* name) { return s.given.count(name) > 0; };
  if (given("alpha") && given("weights")) {
    throw Error(ErrorCode::invalid_argument, "--alpha and --weights exclude each other");
  }
  const bool so3 = s.similarity.registration.search == RotationSearch::so3;
  if (so3 && (given("step") || given("interpolation"))) {
    throw Error(ErrorCode::invalid_argument,
                "--step and --interpolation belong to --search thesis");
  }
  if (!so3 && given("bands")) {
    throw Error(ErrorCode::invalid_argument, "--bands belongs to --search so3");
  }
  if (so3 && s.similarity.normalization == ScaleNormalization::collection_mean) {
    throw Error(ErrorCode::invalid_argument,
                "--normalization collection_mean needs --search thesis");
  }
  const int most = max_fitted_band(s.channel.viewpoints);
  if (s.similarity.bands > most) {
    throw Error(ErrorCode::invalid_argument,
                std::string("--bands ") + std::to_string(s.similarity.bands) + ": at most " +
                    std::to_string(most) + std::string(" at ") +
                    std::to_string(s.channel.viewpoints) + " viewpoints ((L+1)^2 <= N/2)");
  }
}

std::string setting_range(const SettingSpec& spec) {
  const Entry* e = find_entry(spec.name);
  return e ? e->range() : std::string();
}

std::string setting_help(const SettingSpec& spec) {
  std::string line = std::string("--") + std::string(spec.name);
  if (spec.value) line += std::string(" ") + std::string(spec.value);
  line += std::string(": ") + std::string(spec.meaning);
  const std::string range = setting_range(spec);
  if (!range.empty()) line += "; " + range;
  return line;
}

}  // namespace vp

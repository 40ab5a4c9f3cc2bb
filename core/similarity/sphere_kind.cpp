#include "similarity/sphere_kind.h"

namespace vp {

const char* sphere_name(SphereKind kind) {
  switch (kind) {
    case SphereKind::vmi:
      return "vmi";
    case SphereKind::saliency:
      return "saliency";
    case SphereKind::area:
      return "area";
    case SphereKind::entropy:
      return "ve";
    case SphereKind::heuristic:
      return "hm";
    case SphereKind::kullback:
      return "vkl";
    case SphereKind::unstability:
      return "unstability";
  }
  return "?";
}

std::optional<SphereKind> sphere_kind_from_name(std::string_view name) {
  for (SphereKind kind : all_sphere_kinds) {
    if (name == sphere_name(kind)) return kind;
  }
  return std::nullopt;
}

std::string sphere_names() {
  std::string out;
  for (SphereKind kind : all_sphere_kinds) {
    if (!out.empty()) out += ", ";
    out += sphere_name(kind);
  }
  return out;
}

}  // namespace vp

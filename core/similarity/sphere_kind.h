#pragma once
// The spheres a descriptor can hold: one value per viewpoint of a measure of the channel. The
// thesis compares the VMI and saliency spheres (7.1, 7.2); the others are the channel's remaining
// viewpoint measures, kept so that retrieval can weigh them (chosen by cross-validation).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace vp {

enum class SphereKind : std::uint8_t {
  vmi = 0,          ///< viewpoint mutual information I(v,O), eq. (3.4)
  saliency = 1,     ///< viewpoint saliency S(v), eq. (5.7)
  area = 2,         ///< the object's projected area a_t(v) (solid angle), normalized over V
  entropy = 3,      ///< viewpoint entropy H(O|v), eq. (2.8)
  heuristic = 4,    ///< heuristic measure HM, eq. (2.7)
  kullback = 5,     ///< viewpoint Kullback-Leibler distance VKL, eq. (2.9)
  unstability = 6,  ///< viewpoint unstability U(v), eq. (3.10)
};

inline constexpr std::array<SphereKind, 7> all_sphere_kinds{
    SphereKind::vmi,       SphereKind::saliency, SphereKind::area,       SphereKind::entropy,
    SphereKind::heuristic, SphereKind::kullback, SphereKind::unstability};

/// "vmi", "saliency", "area", "ve", "hm", "vkl", "unstability" (the keys of `analyze --json`).
const char* sphere_name(SphereKind kind);
/// The kind of a name; nullopt for an unknown name.
std::optional<SphereKind> sphere_kind_from_name(std::string_view name);
/// Every name, comma-separated (for usage text).
std::string sphere_names();

}  // namespace vp

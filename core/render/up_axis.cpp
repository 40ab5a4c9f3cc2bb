#include "render/up_axis.h"

#include <array>
#include <cctype>

namespace vp {
namespace {

struct AxisEntry {
  UpAxis axis;
  const char* name;
  Vec3 vector;
};

// In the enum's order.
constexpr std::array<AxisEntry, 6> kAxes{{{UpAxis::plus_x, "+X", {1, 0, 0}},
                                          {UpAxis::minus_x, "-X", {-1, 0, 0}},
                                          {UpAxis::plus_y, "+Y", {0, 1, 0}},
                                          {UpAxis::minus_y, "-Y", {0, -1, 0}},
                                          {UpAxis::plus_z, "+Z", {0, 0, 1}},
                                          {UpAxis::minus_z, "-Z", {0, 0, -1}}}};

const AxisEntry& entry(UpAxis axis) {
  return kAxes[static_cast<std::size_t>(axis)];
}

}  // namespace

std::optional<UpAxis> parse_up_axis(std::string_view text) {
  if (text.empty() || text.size() > 2) return std::nullopt;
  char sign = '+';
  if (text.size() == 2) {
    sign = text[0];
    text.remove_prefix(1);
  }
  const char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  for (const AxisEntry& candidate : kAxes) {
    if (candidate.name[0] == sign && candidate.name[1] == letter) return candidate.axis;
  }
  return std::nullopt;
}

std::string up_axis_name(UpAxis axis) {
  return entry(axis).name;
}

Vec3 up_vector(UpAxis axis) {
  return entry(axis).vector;
}

UpAxis format_up_axis(std::string_view format) {
  return format == "stl" ? UpAxis::plus_z : UpAxis::plus_y;
}

}  // namespace vp

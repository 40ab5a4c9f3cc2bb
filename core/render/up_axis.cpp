#include "render/up_axis.h"

#include <cctype>

namespace vp {

std::optional<UpAxis> parse_up_axis(std::string_view text) {
  if (text.empty() || text.size() > 2) return std::nullopt;
  bool negative = false;
  if (text.size() == 2) {
    if (text[0] != '+' && text[0] != '-') return std::nullopt;
    negative = text[0] == '-';
    text.remove_prefix(1);
  }
  switch (std::toupper(static_cast<unsigned char>(text[0]))) {
    case 'X':
      return negative ? UpAxis::minus_x : UpAxis::plus_x;
    case 'Y':
      return negative ? UpAxis::minus_y : UpAxis::plus_y;
    case 'Z':
      return negative ? UpAxis::minus_z : UpAxis::plus_z;
    default:
      return std::nullopt;
  }
}

std::string up_axis_name(UpAxis axis) {
  switch (axis) {
    case UpAxis::plus_x:
      return "+X";
    case UpAxis::minus_x:
      return "-X";
    case UpAxis::plus_y:
      return "+Y";
    case UpAxis::minus_y:
      return "-Y";
    case UpAxis::plus_z:
      return "+Z";
    case UpAxis::minus_z:
      return "-Z";
  }
  return "+Z";
}

Vec3 up_vector(UpAxis axis) {
  switch (axis) {
    case UpAxis::plus_x:
      return {1, 0, 0};
    case UpAxis::minus_x:
      return {-1, 0, 0};
    case UpAxis::plus_y:
      return {0, 1, 0};
    case UpAxis::minus_y:
      return {0, -1, 0};
    case UpAxis::plus_z:
      return {0, 0, 1};
    case UpAxis::minus_z:
      return {0, 0, -1};
  }
  return {0, 0, 1};
}

UpAxis format_up_axis(std::string_view format) {
  return format == "stl" ? UpAxis::plus_z : UpAxis::plus_y;
}

}  // namespace vp

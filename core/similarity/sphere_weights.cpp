#include "similarity/sphere_weights.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "common/error.h"

namespace vp {

std::vector<SphereWeight> parse_sphere_weights(const std::string& text) {
  std::vector<SphereWeight> weights;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos) {
      throw Error(ErrorCode::invalid_argument,
                  "weights are name:weight pairs separated by commas, got '" + item + "'");
    }
    const std::string name = item.substr(0, colon), number = item.substr(colon + 1);
    const auto kind = sphere_kind_from_name(name);
    if (!kind) {
      throw Error(ErrorCode::invalid_argument,
                  "unknown sphere '" + name + "' (known: " + sphere_names() + ")");
    }
    double weight = 0;
    const auto [ptr, ec] = std::from_chars(number.data(), number.data() + number.size(), weight);
    if (ec != std::errc{} || ptr != number.data() + number.size() || !std::isfinite(weight) ||
        weight < 0) {
      throw Error(ErrorCode::invalid_argument,
                  "the weight of " + name + " must be a number >= 0, got '" + number + "'");
    }
    for (const auto& w : weights) {
      if (w.kind == *kind) throw Error(ErrorCode::invalid_argument, name + " is weighted twice");
    }
    weights.push_back({*kind, weight, 1});
    start = end + 1;
  }
  return weights;
}

std::string sphere_weights_text(std::span<const SphereWeight> weights) {
  std::string out;
  for (const auto& w : weights) {
    if (w.weight <= 0) continue;
    char number[32];
    std::snprintf(number, sizeof number, "%g", w.weight);
    if (!out.empty()) out += ',';
    out += sphere_name(w.kind);
    out += ':';
    out += number;
  }
  return out;
}

}  // namespace vp

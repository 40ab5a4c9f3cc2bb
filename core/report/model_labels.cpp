#include "report/model_labels.h"

#include <algorithm>

namespace vp {

std::vector<std::string> model_labels(const std::vector<std::string>& names) {
  if (names.empty()) return {};
  // The longest common prefix, cut back to its last '/': whole directories only.
  std::size_t common = names.front().size();
  for (const auto& name : names) {
    const auto [a, b] = std::mismatch(
        names.front().begin(),
        names.front().begin() + static_cast<std::ptrdiff_t>(std::min(common, name.size())),
        name.begin());
    common = static_cast<std::size_t>(a - names.front().begin());
  }
  const std::size_t slash = names.front().rfind('/', common == 0 ? 0 : common - 1);
  std::size_t cut = (slash == std::string::npos || slash >= common) ? 0 : slash + 1;
  // Never the whole name: a name that is itself a shared directory ("a/") keeps everything.
  for (const auto& name : names) {
    if (cut >= name.size()) cut = 0;
  }
  std::vector<std::string> labels;
  labels.reserve(names.size());
  for (const auto& name : names) labels.push_back(name.substr(cut));
  return labels;
}

}  // namespace vp

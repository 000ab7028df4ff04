#include "foglab/core/did_you_mean.hpp"

#include <algorithm>
#include <utility>

#include "foglab/core/safe_text.hpp"

namespace foglab {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Three rows of the dynamic programme: d[i][j] is the distance between a[0, i) and b[0, j).
  std::vector<std::size_t> before(b.size() + 1), previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        current[j] = std::min(current[j], before[j - 2] + 1);
      }
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::vector<std::string> nearest_names(std::string_view word, const std::vector<std::string>& candidates,
                                       std::size_t max_distance) {
  // A long hostile word is never near a name: skip the quadratic work (names here are under 64 characters).
  constexpr std::size_t kLongestName = 128;
  if (word.size() > kLongestName) return {};
  std::vector<std::pair<std::size_t, std::string>> near;
  for (const std::string& c : candidates) {
    if (c == word || c.size() > kLongestName) continue;
    const std::size_t d = edit_distance(word, c);
    if (d <= max_distance) near.emplace_back(d, c);
  }
  std::stable_sort(near.begin(), near.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::string> names;
  for (auto& [d, name] : near) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(std::move(name));
  }
  return names;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates,
                         std::size_t max_distance) {
  const std::vector<std::string> names = nearest_names(word, candidates, max_distance);
  if (names.empty()) return "";
  std::string text = " (did you mean '" + printable(names[0], kQuotedFieldBytes) + "'";
  if (names.size() > 1) text += " or '" + printable(names[1], kQuotedFieldBytes) + "'";
  return text + "?)";
}

}  // namespace foglab

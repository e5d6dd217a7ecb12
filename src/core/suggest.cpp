#include "core/suggest.h"

#include <algorithm>

namespace prisme {

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t substitute = diagonal + (a[i - 1] != b[j - 1]);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitute});
    }
  }
  return row[b.size()];
}

const std::string* closestMatch(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string* closest = nullptr;
  std::size_t best = std::max<std::size_t>(1, word.size() / 3) + 1;  // a suggestion must be close
  for (const std::string& c : candidates)
    if (std::size_t d = editDistance(word, c); d < best) best = d, closest = &c;
  return closest;
}

}  // namespace prisme

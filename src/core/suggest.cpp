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

namespace {

std::string asciiLower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

}  // namespace

const std::string* closestMatch(std::string_view word, const std::vector<std::string>& candidates) {
  // Case is free: "GGX" is three substitutions from "ggx", yet plainly meant it. Among
  // candidates equally close that way, the one closer as typed wins.
  const std::string folded = asciiLower(word);
  const std::string* closest = nullptr;
  std::size_t best = std::max<std::size_t>(1, word.size() / 3) + 1;  // a suggestion must be close
  std::size_t bestAsTyped = 0;
  for (const std::string& c : candidates) {
    std::size_t d = editDistance(folded, asciiLower(c));
    // `best` starts as a bound to stay below, and becomes a distance to tie once matched.
    if (d > best || (d == best && !closest)) continue;
    std::size_t asTyped = editDistance(word, c);
    if (d == best && asTyped >= bestAsTyped) continue;
    best = d, bestAsTyped = asTyped, closest = &c;
  }
  return closest;
}

std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string* close = closestMatch(word, candidates);
  return close ? "; did you mean '" + *close + "'?" : std::string();
}

}  // namespace prisme

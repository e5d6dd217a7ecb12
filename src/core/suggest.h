#pragma once
// "Did you mean ...?" for mistyped names: scene keys (scene/json_reader.cpp), command-line
// options and subcommands (app/cli_errors.cpp) share one rule for what counts as close.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace prisme {

// Levenshtein distance: insertions, deletions and substitutions, each costing 1.
std::size_t editDistance(std::string_view a, std::string_view b);

// The candidate closest to `word` by edit distance with ASCII case ignored, or nullptr when
// none is close: the distance must stay below max(1, |word| / 3) + 1, so "colour" finds
// nothing among {"kd", "ks"} while "kD" finds "kd" and "GGX" finds "ggx". Ties go to the
// candidate closer as typed, then to the earlier one.
const std::string* closestMatch(std::string_view word, const std::vector<std::string>& candidates);

// "; did you mean 'x'?" with x the closest match, for appending to an "unknown ..." message;
// empty when nothing is close.
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace prisme

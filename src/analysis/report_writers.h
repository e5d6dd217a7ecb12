#pragma once
// The text outputs of `compare`: a Markdown and a CSV table of the final figures, a CSV of
// every sweep level, and one JSON document with everything, for scripts.
#include <string>
#include <vector>

#include "analysis/compare.h"
#include "analysis/json_writer.h"

namespace prisme::analysis {

std::string markdownTable(const SceneComparison& c);
std::string csvTable(const SceneComparison& c);
std::string sweepCsv(const SceneComparison& c);
std::string comparisonJson(const SceneComparison& c);
void writeComparison(JsonWriter& w, const SceneComparison& c);

// Several scenes: one table per scene after a line naming it, and a JSON array.
std::string summaryMarkdown(const std::vector<SceneComparison>& all);
std::string summaryJson(const std::vector<SceneComparison>& all);

// Equal-time comparison: the error of each representation at equalTimePoint (with a budget:
// the final error, reached within it), and the closest one. Empty name when unknown.
struct EqualTime {
  double seconds = 0.0;
  std::vector<std::pair<std::string, std::optional<double>>> errors;
  std::string closest;
};
std::optional<EqualTime> equalTime(const SceneComparison& c);

// "%.*f" and "%.3g" without iostream state.
std::string fixed(double v, int decimals);
std::string sig(double v, int digits = 3);

}  // namespace prisme::analysis

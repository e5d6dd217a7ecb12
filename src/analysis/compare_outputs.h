#pragma once
// Writes every output file of a comparison and records their names in c.files.
#include <string>
#include <vector>

#include "analysis/compare.h"

namespace prisme::analysis {

// table.md, table.csv, sweep.csv, compare.json, heatmap_<repr>.png, contact_sheet.png,
// error_vs_time.svg, error_vs_samples.svg (and <repr>.exr, reference.exr on request).
void writeSceneOutputs(SceneComparison& c, const std::string& dir, const CompareOptions& o);

// For several scenes: summary.md, summary.json and a combined error_vs_samples.svg.
void writeSummaryOutputs(const std::vector<SceneComparison>& all, const std::string& dir);

void writeTextFile(const std::string& path, const std::string& text);

}  // namespace prisme::analysis

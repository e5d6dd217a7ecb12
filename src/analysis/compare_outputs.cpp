#include "analysis/compare_outputs.h"

#include <filesystem>
#include <fstream>

#include "analysis/compare_plots.h"
#include "analysis/contact_sheet.h"
#include "analysis/heatmap.h"
#include "analysis/report_writers.h"
#include "core/error.h"
#include "image/display.h"
#include "scene/json.h"

namespace fs = std::filesystem;

namespace prisme::analysis {

void writeTextFile(const std::string& path, const std::string& text) {
  // Written beside and renamed, so a reader (a script polling the directory) never sees
  // half a table.
  std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) throw Error("cannot write '" + path + "'");
  }
  fs::rename(tmp, path);
}

namespace {

SheetCell displayCell(const XyzImage& img, const DisplayTransform& ocio,
                      std::vector<std::string> caption) {
  std::vector<float> rgb = toLinearRec709(img);
  std::string display = ocio.defaultDisplay();
  SheetCell cell;
  cell.rgb = ocio.toDisplay8(rgb.data(), img.width, img.height, "Linear Rec.709 (sRGB)", display,
                             ocio.defaultView(display));
  cell.width = img.width;
  cell.height = img.height;
  cell.caption = std::move(caption);
  return cell;
}

std::map<std::string, std::string> pngText(const SceneComparison& c) {
  return {{"Software", "prisme " PRISME_VERSION}, {"Source", c.scenePath}};
}

// What prisme diff and a reader need to know of a saved image: its scene (by absolute path,
// for the white point) and what rendered it.
ExrImage savedExr(const XyzImage& image, const SceneComparison& c, const std::string& what,
                  int spp) {
  ExrImage exr = toExr(image);
  std::error_code ec;
  exr.stringAttributes["prisme:scene"] = fs::absolute(c.scenePath, ec).lexically_normal().string();
  exr.stringAttributes["prisme:representation"] = what;
  if (spp > 0) exr.stringAttributes["prisme:spp"] = std::to_string(spp);
  exr.stringAttributes["prisme:seed"] = std::to_string(c.seed);
  exr.stringAttributes["prisme:labWhite"] = c.white.name;
  return exr;
}

// The files an earlier compare recorded in DIR/compare.json, by plain name: what this run
// does not write again would stay beside its outputs as if it belonged to them (the heat
// map of a representation no longer compared).
std::vector<std::string> earlierOutputs(const std::string& dir) {
  std::vector<std::string> names;
  const fs::path json = fs::path(dir) / "compare.json";
  std::error_code ec;
  if (!fs::is_regular_file(json, ec)) return names;
  try {
    const auto doc = json::Document::load(json.string());
    if (const json::Value* files = doc->root().find("files"); files && files->isObject())
      for (const json::Member& m : files->members())
        if (m.value.isString() && fs::path(m.value.asString()).filename() == m.value.asString())
          names.push_back(m.value.asString());
  } catch (const Error&) {
    // Not a compare.json this program wrote: nothing in it is known to be an output.
  }
  return names;
}

}  // namespace

void writeSceneOutputs(SceneComparison& c, const std::string& dir, const CompareOptions& o) {
  auto path = [&](const std::string& name) { return (fs::path(dir) / name).string(); };
  const std::vector<std::string> earlier = earlierOutputs(dir);
  for (const ReprComparison& r : c.reprs) {
    std::string name = "heatmap_" + fileSafe(r.name) + ".png";
    HeatmapStyle style;
    style.maxDeltaE = o.heatmapMax;
    style.title = r.name + "  DE2000 MEAN " + fixed(r.last().error.total.mean, 2) + "  P95 " +
                  fixed(r.last().error.total.p95, 2);
    drawHeatmap(r.map, style).writePng(path(name), pngText(c));
    c.files["heatmap:" + r.name] = name;
    if (o.saveExr) {
      std::string exr = fileSafe(r.name) + ".exr";
      writeExr(path(exr), savedExr(r.image, c, r.name, r.last().spp));
      c.files["exr:" + r.name] = exr;
    }
  }
  if (o.saveExr) {
    writeExr(path("reference.exr"),
             savedExr(c.referenceImage, c,
                      c.reference.fromFile ? "file " + c.reference.representation
                                           : c.reference.representation,
                      c.reference.fromFile ? 0 : c.reference.spp));
    c.files["exr:reference"] = "reference.exr";
  }

  DisplayTransform ocio = DisplayTransform::builtIn();
  std::vector<SheetCell> cells;
  cells.push_back(displayCell(
      c.referenceImage, ocio,
      {"REFERENCE", c.reference.fromFile ? "EXR FILE"
                                         : c.reference.representation + " " +
                                               std::to_string(c.reference.spp) + " SPP"}));
  for (const ReprComparison& r : c.reprs)
    cells.push_back(displayCell(
        r.image, ocio,
        {r.name + " " + std::to_string(r.last().spp) + " SPP",
         "DE " + fixed(r.last().error.total.mean, 2) + "  " + sig(r.last().seconds) + " S"}));
  drawContactSheet(cells).writePng(path("contact_sheet.png"), pngText(c));
  c.files["contact_sheet"] = "contact_sheet.png";

  writeTextFile(path("error_vs_time.svg"), renderSvg(errorVsTimePlot(c)));
  c.files["error_vs_time"] = "error_vs_time.svg";
  writeTextFile(path("error_vs_samples.svg"), renderSvg(errorVsSamplesPlot({&c})));
  c.files["error_vs_samples"] = "error_vs_samples.svg";
  c.files["table_md"] = "table.md";
  c.files["table_csv"] = "table.csv";
  c.files["sweep_csv"] = "sweep.csv";
  c.files["json"] = "compare.json";
  writeTextFile(path("table.md"), markdownTable(c));
  writeTextFile(path("table.csv"), csvTable(c));
  writeTextFile(path("sweep.csv"), sweepCsv(c));
  writeTextFile(path("compare.json"), comparisonJson(c));
  for (const std::string& name : earlier) {
    bool rewritten = false;
    for (const auto& [role, file] : c.files) rewritten = rewritten || file == name;
    std::error_code ec;
    if (!rewritten) fs::remove(path(name), ec);
  }
}

void writeSummaryOutputs(const std::vector<SceneComparison>& all, const std::string& dir) {
  auto path = [&](const std::string& name) { return (fs::path(dir) / name).string(); };
  std::vector<const SceneComparison*> scenes;
  for (const SceneComparison& c : all) scenes.push_back(&c);
  writeTextFile(path("error_vs_samples.svg"), renderSvg(errorVsSamplesPlot(scenes)));
  writeTextFile(path("summary.md"), summaryMarkdown(all));
  writeTextFile(path("summary.json"), summaryJson(all));
}

}  // namespace prisme::analysis

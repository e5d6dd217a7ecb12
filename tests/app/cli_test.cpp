// The prisme binary end to end: located scene errors, no output left behind, outputs and
// their metadata, determinism across thread counts, output kinds by extension, output
// problems found before rendering, the printed summary, and usage errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <regex>

#include "../support/run_command.h"
#include "../support/temp_dir_test.h"
#include "image/exr_io.h"
#include "image/png_io.h"
#include "image/spectral_channels.h"

namespace fs = std::filesystem;

namespace {

using prisme::testing::CommandResult;
using prisme::testing::runPrisme;
using prisme::testing::runShell;

// How many Fichet spectral channels an EXR has, and the shortest wavelength among them.
std::pair<int, double> spectralChannels(const prisme::ExrImage& img) {
  int count = 0;
  double lowest = 1e9;
  for (const std::string& name : img.channelNames)
    if (auto nm = prisme::parseSpectralChannel(name)) {
      ++count;
      lowest = std::min(lowest, *nm);
    }
  return {count, lowest};
}

class Cli : public prisme::testing::TempDirTest {
 protected:
  Cli() : TempDirTest("prisme_cli") {}
  // Renders `scene` and expects failure with `message`, and no file at all in the
  // output directory afterwards (no EXR, no PNG, no temporary).
  void expectRefused(const std::string& scene, const std::string& message) {
    std::string out = (dir_ / "out").string();
    fs::create_directories(out);
    CommandResult r = runPrisme("render " + scene + " -q -o " + out + "/image.exr");
    EXPECT_NE(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_empty(out)) << "output left behind for " << scene;
  }
};

const char* kTinyScene = R"({
  "camera": {"position": [0, 0, -3], "look_at": [0, 0, 0], "fov": 40, "resolution": [16, 12]},
  "render": {"spp": 4},
  "materials": {"grey": {"type": "lambert", "kd": 0.5}},
  "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "grey"}],
  "lights": [{"type": "environment", "radiance": "d65"}]
})";

TEST_F(Cli, MalformedJsonIsLocatedAndLeavesNoOutput) {
  std::string scene = write("bad.json", "{\n  \"camera\": {\"fov\": 40,}\n}\n");
  expectRefused(scene, "bad.json:2:");
  expectRefused(scene, "^");
}

TEST_F(Cli, UnknownKeyIsNamedWithTheAllowedOnes) {
  std::string text = kTinyScene;
  text.replace(text.find("\"kd\""), 4, "\"colour\"");
  std::string scene = write("unknown.json", text);
  expectRefused(scene, "unknown key 'colour'");
  expectRefused(scene, "unknown.json:4:");
}

TEST_F(Cli, MissingObjNamesThePathAndTheSceneLine) {
  std::string text = kTinyScene;
  text.replace(text.find("{\"type\": \"sphere\""), 0,
               "{\"type\": \"obj\", \"file\": \"nowhere.obj\", \"material\": \"grey\"}, ");
  std::string scene = write("missing.json", text);
  expectRefused(scene, "nowhere.obj");
  expectRefused(scene, "missing.json:5:");
}

TEST_F(Cli, ObjWithOutOfRangeIndexNamesTheObjLine) {
  write("broken.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  std::string text = kTinyScene;
  text.replace(text.find("{\"type\": \"sphere\""), 0,
               "{\"type\": \"obj\", \"file\": \"broken.obj\", \"material\": \"grey\"}, ");
  std::string scene = write("broken.json", text);
  expectRefused(scene, "broken.obj:4:");
  expectRefused(scene, "out of range");
}

TEST_F(Cli, RenderWritesExrWithMetadataAndSpectralChannelsAndAPng) {
  std::string scene = write("tiny.json", kTinyScene);
  std::string exr = (dir_ / "tiny.exr").string();
  CommandResult r = runPrisme("render " + scene + " -q --repr full:10 --xyz --spectral -o " + exr);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("samples/s"), std::string::npos);
  EXPECT_NE(r.output.find("rays/s"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "tiny.png"));
  prisme::ExrImage img = prisme::readExr(exr);
  EXPECT_EQ(img.width, 16);
  EXPECT_EQ(img.height, 12);
  EXPECT_EQ(img.stringAttributes.at("prisme:representation"), "full:10");
  EXPECT_EQ(img.stringAttributes.at("prisme:spp"), "4");
  EXPECT_EQ(img.stringAttributes.at("spectralLayoutVersion"), "1.0");
  EXPECT_TRUE(img.stringAttributes.count("prisme:renderSeconds"));
  EXPECT_NE(img.stringAttributes.at("prisme:scene").find("tiny.json"), std::string::npos);
  auto [spectral, lowest] = spectralChannels(img);
  // full:10 over 360-830 nm: 48 bins (D65 emits below 360 nm, but nothing responds there).
  EXPECT_NEAR(lowest, 360.0, 1e-6);
  EXPECT_EQ(spectral, 48);
  for (const char* c : {"R", "G", "B", "X", "Y", "Z"}) EXPECT_GE(img.findChannel(c), 0) << c;
}

// A black light over materials that only reflect: the UV cannot reach the eye (reflection
// keeps the wavelength, the observer is zero below 360 nm), so no bins are spent on it.
TEST_F(Cli, UvLightWithoutAUvResponseKeepsTheSpectralChannelsAt360nm) {
  std::string text = kTinyScene;
  text.replace(text.find("\"d65\""), 5, "\"blacklight_365\"");
  std::string scene = write("uv.json", text);
  std::string exr = (dir_ / "uv.exr").string();
  CommandResult r =
      runPrisme("render " + scene + " -q --no-png --repr full:10 --spectral -o " + exr);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  prisme::ExrImage img = prisme::readExr(exr);
  auto [spectral, lowest] = spectralChannels(img);
  EXPECT_NEAR(lowest, 360.0, 1e-6);
  EXPECT_EQ(spectral, 48);
}

TEST_F(Cli, SameSeedWithOneAndTwoThreadsGivesBitIdenticalPixels) {
  std::string scene = write("tiny.json", kTinyScene);
  for (const char* repr : {"rgb", "hero:4"}) {
    std::string a = (dir_ / "a.exr").string(), b = (dir_ / "b.exr").string();
    ASSERT_EQ(runPrisme("render " + scene + " -q --no-png --threads 1 --seed 5 --repr " + repr +
                        " -o " + a)
                  .exitCode,
              0);
    ASSERT_EQ(runPrisme("render " + scene + " -q --no-png --threads 2 --seed 5 --repr " + repr +
                        " -o " + b)
                  .exitCode,
              0);
    prisme::ExrImage ia = prisme::readExr(a), ib = prisme::readExr(b);
    ASSERT_EQ(ia.channelNames, ib.channelNames);
    // Everything but the render time, which is metadata, must be identical bit for bit.
    for (size_t c = 0; c < ia.channels.size(); ++c)
      EXPECT_EQ(ia.channels[c], ib.channels[c]) << repr;
  }
}

TEST_F(Cli, UnknownViewIsRefusedBeforeRendering) {
  std::string scene = write("tiny.json", kTinyScene);
  expectRefused(scene + " --view Nope", "Nope");
}

// Output problems are found before the render: the summary line ("rendered ...") never
// appears.
TEST_F(Cli, PngOutputWritesOnlyADisplayPng) {
  std::string scene = write("tiny.json", kTinyScene);
  std::string png = (dir_ / "x.png").string();
  CommandResult r = runPrisme("render " + scene + " -q -o " + png);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  int w = 0, h = 0;
  EXPECT_EQ(prisme::readPng8(png, w, h).size(), 16u * 12u * 3u);
  EXPECT_FALSE(fs::exists(dir_ / "x.exr"));
  EXPECT_NE(r.output.find("wrote " + png + "\n"), std::string::npos) << r.output;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 2)
      << "tiny.json and x.png only";
}

TEST_F(Cli, UnknownOutputExtensionIsRefusedBeforeRendering) {
  std::string scene = write("tiny.json", kTinyScene);
  std::string out = (dir_ / "out").string();
  fs::create_directories(out);
  CommandResult r = runPrisme("render " + scene + " -q -o " + out + "/image.tiff");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("unknown image extension '.tiff'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(".exr or .png"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("rendered"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(out));
}

TEST_F(Cli, PngOutputWithExrOnlyOptionsIsRefused) {
  std::string scene = write("tiny.json", kTinyScene);
  CommandResult r = runPrisme("render " + scene + " -q --xyz -o " + (dir_ / "x.png").string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("--xyz applies to the EXR only"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

TEST_F(Cli, MissingOutputDirectoryIsRefusedBeforeRendering) {
  std::string scene = write("tiny.json", kTinyScene);
  CommandResult r =
      runPrisme("render " + scene + " -q -o " + (dir_ / "nowhere" / "x.exr").string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("rendered"), std::string::npos) << r.output;
}

TEST_F(Cli, ExistingDirectoryAsOutputIsRefusedBeforeRendering) {
  std::string scene = write("tiny.json", kTinyScene);
  fs::create_directories(dir_ / "out" / "image.exr");
  CommandResult r =
      runPrisme("render " + scene + " -q -o " + (dir_ / "out" / "image.exr").string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("is an existing directory"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("rendered"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(dir_ / "out" / "image.exr"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "image.png"));
}

TEST_F(Cli, DirectoryAtThePngNameKeepsTheEarlierExr) {
  std::string scene = write("tiny.json", kTinyScene);
  std::string exr = write("x.exr", "the earlier render");
  fs::create_directories(dir_ / "x.png");
  CommandResult r = runPrisme("render " + scene + " -q -o " + exr);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find((dir_ / "x.png").string()), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("rendered"), std::string::npos) << r.output;
  std::ifstream in(exr);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "the earlier render");
}

TEST_F(Cli, SpectralWithoutAFullRepresentationIsRefusedBeforeRendering) {
  std::string scene = write("tiny.json", kTinyScene);
  expectRefused(scene + " --repr rgb --spectral", "--spectral needs a full:STEP representation");
}

TEST_F(Cli, SummaryPrintsTimesAndRatesWithUnitsAndNoExponent) {
  std::string scene = write("tiny.json", kTinyScene);
  CommandResult r = runPrisme("render " + scene + " -q --no-png -o " + (dir_ / "x.exr").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  // At most three significant digits per number, each followed by its unit.
  const std::string n = R"(([1-9][0-9]{0,2}|[1-9]\.[0-9]{1,2}|[1-9][0-9]\.[0-9]))";
  // A grey sphere alone under D65: the plan picks the local model in rgb.
  const std::regex summary("spp, rgb, local\\) in " + n + " (ns|µs|ms|s): " + n +
                           "( [kMGTP])? samples/s, " + n + "( [kMGTP])? rays/s\n");
  EXPECT_TRUE(std::regex_search(r.output, summary)) << r.output;
  EXPECT_EQ(r.output.rfind("plan: local, rgb (360-830 nm), depth 0; effects: none", 0), 0u)
      << "the plan is the first line: " << r.output;
  EXPECT_EQ(r.output.find("e+"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("e-"), std::string::npos) << r.output;
}

TEST_F(Cli, ZeroSppNamesReadableBounds) {
  std::string scene = write("tiny.json", kTinyScene);
  CommandResult r = runPrisme("render " + scene + " -q --spp 0");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("from 1 to 16777216"), std::string::npos) << r.output;
  EXPECT_LT(r.output.size(), 200u) << r.output;
}

// Every value or combination of options that cannot work is a command-line error (exit 2),
// found before the scene is rendered: a representation, a shard, an output's extension, an
// option for the EXR given to a PNG-only render.
TEST_F(Cli, BadOptionValuesAndCombinationsExitWithTwoAndWriteNothing) {
  std::string scene = write("tiny.json", kTinyScene);
  const std::string out = (dir_ / "out.exr").string();
  const std::pair<std::string, std::string> cases[] = {
      {"--repr full:0 -o " + out, "the bin width STEP (nm) of full:STEP"},
      {"--repr bogus -o " + out, "unknown representation 'bogus'"},
      {"--shard 3/3 -o " + out, "I must be between 0 and N-1 = 2"},
      {"--shard a/b -o " + out, "I and N must be whole numbers"},
      {"--shard 0/3 --resume " + scene + " -o " + out, "a shard cannot --resume"},
      {"-o " + (dir_ / "a.tif").string(), "unknown image extension '.tif'"},
      {"-o " + out + " --png " + (dir_ / "a.exr").string(), "unknown image extension '.exr'"},
      {"-o " + (dir_ / "c.png").string() + " --xyz", "--xyz applies to the EXR only"},
      {"--spectral -r rgb -o " + out, "--spectral needs a full:STEP representation"},
      {"--reradiated -r full:5 -o " + out, "has no fluorescent material"},
  };
  for (const auto& [args, message] : cases) {
    CommandResult r = runPrisme("render " + scene + " -q " + args);
    EXPECT_EQ(r.exitCode, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << ": " << r.output;
  }
  EXPECT_EQ(runPrisme("plan " + scene + " -r full:0").exitCode, 2);
  EXPECT_EQ(
      runPrisme("compare " + scene + " --repr rgb,full:0 -o " + (dir_ / "cmp").string()).exitCode,
      2);
  EXPECT_FALSE(fs::exists(dir_ / "cmp"));
  // The 16x12 image is one 16x16 tile: a second tile shard would have nothing to render.
  CommandResult shards = runPrisme("render " + scene + " -q --shard 1/2 -o " + out);
  EXPECT_NE(shards.exitCode, 0);
  EXPECT_NE(shards.output.find("so 1 of 2 shards would have nothing to render"), std::string::npos)
      << shards.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, MistypedFlagAndSubcommandGetASuggestion) {
  std::string scene = write("tiny.json", kTinyScene);
  CommandResult flag = runPrisme("render " + scene + " -q --sp 4");
  EXPECT_EQ(flag.exitCode, 2) << "a command-line error";
  EXPECT_NE(flag.output.find("unknown option '--sp' for 'prisme render'; did you mean '--spp'?"),
            std::string::npos)
      << flag.output;
  CommandResult command = runPrisme("rendr " + scene);
  EXPECT_EQ(command.exitCode, 2);
  // A value out of range is a command-line error too (CLI11's own code was 105).
  EXPECT_EQ(runPrisme("render " + scene + " -q --exposure nan").exitCode, 2);
  EXPECT_NE(command.output.find("unknown command 'rendr'; did you mean 'render'?"),
            std::string::npos)
      << command.output;
  EXPECT_EQ(flag.output.find("rendered"), std::string::npos) << flag.output;
}

TEST_F(Cli, MontageRefusesAnOutputThatIsNotAPngOrIsAnInput) {
  std::string scene = write("tiny.json", kTinyScene);
  std::string png = (dir_ / "a.png").string();
  ASSERT_EQ(runPrisme("render " + scene + " -q -o " + png).exitCode, 0);
  auto before = fs::last_write_time(png);
  CommandResult self = runPrisme("montage " + png + " -o " + png);
  EXPECT_NE(self.exitCode, 0);
  EXPECT_NE(self.output.find("would overwrite the input"), std::string::npos) << self.output;
  EXPECT_EQ(fs::last_write_time(png), before);
  CommandResult exr = runPrisme("montage " + png + " -o " + (dir_ / "sheet.exr").string());
  EXPECT_NE(exr.exitCode, 0);
  EXPECT_NE(exr.output.find("unknown image extension '.exr'; the image kind follows the "
                            "extension: use .png"),
            std::string::npos)
      << exr.output;
  EXPECT_FALSE(fs::exists(dir_ / "sheet.exr"));
}

TEST_F(Cli, MontageSizeZoomsEveryImageByOneIntegerFactor) {
  std::string scene = write("tiny.json", kTinyScene);  // 16x12
  std::string png = (dir_ / "a.png").string();
  ASSERT_EQ(runPrisme("render " + scene + " -q -o " + png).exitCode, 0);
  const std::string plain = (dir_ / "plain.png").string(), zoomed = (dir_ / "zoomed.png").string();
  ASSERT_EQ(runPrisme("montage " + png + " -o " + plain).exitCode, 0);
  // 128 / 16 = zoom 8: the cell grows by 7 image heights, the caption stays.
  ASSERT_EQ(runPrisme("montage " + png + " --size 128 -o " + zoomed).exitCode, 0);
  int wPlain = 0, hPlain = 0, wZoomed = 0, hZoomed = 0;
  prisme::readPng8(plain, wPlain, hPlain);
  prisme::readPng8(zoomed, wZoomed, hZoomed);
  EXPECT_EQ(hZoomed - hPlain, 7 * 12);
  EXPECT_GE(wZoomed, 8 * 16);
  CommandResult zero = runPrisme("montage " + png + " --size 0 -o " + zoomed);
  EXPECT_NE(zero.exitCode, 0);
  EXPECT_NE(zero.output.find("--size"), std::string::npos) << zero.output;
}

TEST_F(Cli, DiffRefusesAnUnwritableHeatmapBeforeReadingTheImages) {
  // The input is no EXR: reading it first would report that instead.
  std::string a = write("a.exr", "not an exr");
  CommandResult r =
      runPrisme("diff " + a + " " + a + " --heatmap " + (dir_ / "nowhere" / "h.png").string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
  CommandResult ext = runPrisme("diff " + a + " " + a + " --heatmap " + (dir_ / "h.jpg").string());
  EXPECT_NE(ext.exitCode, 0);
  EXPECT_NE(ext.output.find("unknown image extension '.jpg'"), std::string::npos) << ext.output;
}

TEST_F(Cli, CompareRefusesAFileAsOutputDirectoryBeforeRendering) {
  std::string scene = write("tiny.json", kTinyScene);
  std::string file = write("taken", "a file, not a directory");
  CommandResult r = runPrisme("compare " + scene + " -q --no-cache -r rgb -o " + file);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("it exists and is not a directory"), std::string::npos) << r.output;
}

// Names too long for the file system once failed only when the first file was written, after
// the render (the EXR's rename, the reference cache's directory).
TEST_F(Cli, OutputNamesTooLongForTheFileSystemAreRefusedBeforeRendering) {
  std::string scene = write("tiny.json", kTinyScene);
  const std::string longName = (dir_ / std::string(300, 'b')).string();
  for (const std::string& args :
       {"render " + scene + " -q -o " + longName + ".exr",
        "render " + scene + " -q -o " + (dir_ / "ok.exr").string() + " --png " + longName + ".png",
        "compare " + scene + " -q -r rgb -o " + (dir_ / "cmp").string() + " --cache-dir " +
            longName}) {
    CommandResult r = runPrisme(args);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("bytes long, more than the 255 its file system allows"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(r.output.find("rendering"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir_ / "ok.exr"));
  EXPECT_FALSE(fs::exists(dir_ / "cmp"));
}

// -r and --sampler take one comma-separated argument per occurrence: an unbounded list once
// took the scene after it for a representation ("unknown representation 'tiny.json'").
TEST_F(Cli, CompareListOptionsBeforeTheSceneLeaveTheSceneAlone) {
  std::string scene = write("tiny.json", kTinyScene);
  const fs::path out = dir_ / "cmp";
  CommandResult r = runPrisme("compare -r rgb,meyer -r hero:4 --sampler sobol " + scene +
                              " -q --no-cache --spp 2 --reference-spp 2 -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string table = read((out / "table.csv").string());
  for (const char* repr : {"rgb", "meyer", "hero:4"})
    EXPECT_NE(table.find(std::string("\n") + repr + ","), std::string::npos) << repr << table;
}

// A shard's part carries resume sums too, but --resume refuses parts: the advice is merge.
TEST_F(Cli, CompareRefusesAShardPartAsReferenceWithTheAdviceToMerge) {
  std::string scene = write("tiny.json", kTinyScene);
  const std::string part = (dir_ / "part.exr").string();
  CommandResult shard =
      runPrisme("render " + scene + " -q --shard 0/2 --shard-by samples -o " + part);
  ASSERT_EQ(shard.exitCode, 0) << shard.output;
  CommandResult r = runPrisme("compare " + scene + " -q --no-cache -r rgb --reference-exr " + part +
                              " -o " + (dir_ / "cmp").string());
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("it is one part of a sharded render; combine the parts with prisme "
                          "merge"),
            std::string::npos)
      << r.output;
}

TEST_F(Cli, CompareRefusesAnUnknownWhitePointBeforeRendering) {
  std::string scene = write("tiny.json", kTinyScene);
  CommandResult r =
      runPrisme("compare " + scene + " -r rgb --white-point zero -o " + (dir_ / "cmp").string());
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("--white-point: no spectrum named 'zero'"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("reference"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "cmp"));
}

TEST_F(Cli, CompareRefusesTwoScenesThatWouldShareADirectory) {
  fs::create_directories(dir_ / "a");
  fs::create_directories(dir_ / "b");
  std::string one = write("a/tiny.json", kTinyScene);
  std::string two = write("b/tiny.json", kTinyScene);
  CommandResult r = runPrisme("compare " + one + " " + two + " -q --no-cache -r rgb -o " +
                              (dir_ / "study").string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("would both write to"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "study"));
}

TEST_F(Cli, ProfileWritesOneSvgPointPerPixelAndRefusesBadRowsAndExtensions) {
  std::string scene = write("tiny.json", kTinyScene);
  std::string exr = (dir_ / "tiny.exr").string();
  ASSERT_EQ(runPrisme("render " + scene + " -q --no-png -o " + exr).exitCode, 0);
  std::string svg = (dir_ / "row.svg").string();
  CommandResult ok = runPrisme("profile " + exr + " --row 3 -o " + svg);
  ASSERT_EQ(ok.exitCode, 0) << ok.output;
  EXPECT_NE(ok.output.find("Y along row 3, 16 pixels"), std::string::npos) << ok.output;
  std::ifstream in(svg);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<polyline"), std::string::npos);
  CommandResult row = runPrisme("profile " + exr + " --row 12 -o " + (dir_ / "b.svg").string());
  EXPECT_NE(row.exitCode, 0);
  EXPECT_NE(row.output.find("--row 12: " + exr + " has rows 0 to 11"), std::string::npos)
      << row.output;
  CommandResult ext = runPrisme("profile " + exr + " -o " + (dir_ / "b.png").string());
  EXPECT_NE(ext.exitCode, 0);
  EXPECT_NE(ext.output.find("the profile is written as SVG"), std::string::npos) << ext.output;
  EXPECT_FALSE(fs::exists(dir_ / "b.svg"));
  EXPECT_FALSE(fs::exists(dir_ / "b.png"));
}

TEST_F(Cli, PlanPrintsTheScenesWarningsAsARenderDoes) {
  std::string text = kTinyScene;
  std::string materials = R"("grey": {"type": "lambert", "kd": 0.5})";
  text.replace(text.find(materials), materials.size(),
               materials + R"(, "unused": {"type": "lambert", "kd": 0.2})");
  std::string scene = write("unused.json", text);
  CommandResult plan = runPrisme("plan " + scene);
  ASSERT_EQ(plan.exitCode, 0) << plan.output;
  const std::string warning = "material 'unused' is defined but no shape uses it";
  EXPECT_NE(plan.output.find("unused.json:4:"), std::string::npos) << plan.output;
  EXPECT_NE(plan.output.find(warning), std::string::npos) << plan.output;
  CommandResult render = runPrisme("render " + scene + " -q -o " + (dir_ / "u.exr").string());
  ASSERT_EQ(render.exitCode, 0) << render.output;
  EXPECT_NE(render.output.find(warning), std::string::npos) << render.output;
}

TEST_F(Cli, RenderWarnsOnceThatThePathTracerShadesGouraudLikePhong) {
  std::string text = kTinyScene;
  std::string sphere = R"("radius": 1, "material": "grey"})";
  text.replace(text.find(sphere), sphere.size(),
               R"("radius": 1, "tessellation": 8, "shading": "gouraud", "material": "grey"},
                  {"type": "sphere", "center": [0, 0, 3], "radius": 1, "tessellation": 8,
                   "shading": "gouraud", "material": "grey"})");
  std::string scene = write("gouraud.json", text);
  CommandResult r = runPrisme("render " + scene + " -q -o " + (dir_ / "g.exr").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string warning =
      "prisme: warning: gouraud shading is a local-model technique; path shades it per hit "
      "like phong";
  size_t first = r.output.find(warning);
  ASSERT_NE(first, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(warning, first + 1), std::string::npos) << r.output;
  // The integrator named on the command line, not the scene file's, is the one warned about.
  CommandResult whitted =
      runPrisme("render " + scene + " -q --integrator whitted -o " + (dir_ / "w.exr").string());
  ASSERT_EQ(whitted.exitCode, 0) << whitted.output;
  EXPECT_NE(whitted.output.find("whitted shades it per hit like phong"), std::string::npos)
      << whitted.output;
  CommandResult local =
      runPrisme("render " + scene + " -q --integrator local -o " + (dir_ / "l.exr").string());
  ASSERT_EQ(local.exitCode, 0) << local.output;
  EXPECT_EQ(local.output.find("gouraud shading"), std::string::npos) << local.output;
}

// prisme's own options, through the binary: readable bounds (no 300-digit double), and a
// negative seed refused instead of wrapping.
TEST_F(Cli, NumericOptionsStateTheirBoundsReadably) {
  std::string scene = write("scene.json", kTinyScene);
  std::string out = (dir_ / "x.exr").string();
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--checkpoint 0", "expected a number greater than 0"},
           {"--seed -1", "not a whole number from 0 to 2^53"},
           {"--texture-memory 0", "expected a number from 1 to 1048576"}}) {
    CommandResult r = runPrisme("render " + scene + " -q -o " + out + " " + args);
    EXPECT_NE(r.exitCode, 0) << args;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << ": " << r.output;
    EXPECT_EQ(r.output.find("179769"), std::string::npos) << args << ": " << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
}

// A spectrum file with several value columns: prisme spectrum asks for one and reads the one
// named, as a scene's {"file", "column"} does.
TEST_F(Cli, SpectrumOfAFileWithSeveralColumnsAsksForOneAndReadsTheOneNamed) {
  std::string file =
      write("two.spd", "# columns: wavelength_nm flat ramp\n400 0.5 0.2\n700 0.5 0.8\n");
  CommandResult ambiguous = runPrisme("spectrum " + file);
  EXPECT_NE(ambiguous.exitCode, 0);
  EXPECT_NE(ambiguous.output.find("has 2 value columns (flat, ramp); pick one with --column NAME"),
            std::string::npos)
      << ambiguous.output;
  CommandResult unknown = runPrisme("spectrum " + file + " --column slope");
  EXPECT_NE(unknown.exitCode, 0);
  EXPECT_NE(unknown.output.find("has no such column; its columns: flat, ramp"), std::string::npos)
      << unknown.output;
  // The flat column is a grey: equal linear sRGB channels; the ramp is not.
  CommandResult flat = runPrisme("spectrum " + file + " --column flat");
  ASSERT_EQ(flat.exitCode, 0) << flat.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(flat.output, m, std::regex(R"(XYZ\s+(\S+) (\S+) (\S+))")))
      << flat.output;
  EXPECT_NEAR(std::stod(m[2]), 0.5, 0.01) << flat.output;  // Y of a 0.5 reflectance under D65
  CommandResult ramp = runPrisme("spectrum " + file + " --column ramp");
  ASSERT_EQ(ramp.exitCode, 0) << ramp.output;
  EXPECT_NE(ramp.output, flat.output);
}

// A lamp's file says what it is, as the built-in lamps do: the same bytes give the same
// colour whether they are d65 or a file.
TEST_F(Cli, SpectrumReadsTheKindHeaderOfAFileAsOfABuiltInSpectrum) {
  std::ifstream in(std::string(PRISME_SOURCE_DIR) + "/spectra/d65.spd");
  std::string d65((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string lamp = write("lamp.spd", d65);
  CommandResult a = runPrisme("spectrum d65"), b = runPrisme("spectrum " + lamp);
  ASSERT_EQ(a.exitCode, 0) << a.output;
  ASSERT_EQ(b.exitCode, 0) << b.output;
  const auto xyz = [](const std::string& text) {
    std::smatch m;
    return std::regex_search(text, m, std::regex(R"(XYZ\s+.*)")) ? m.str() : std::string("none");
  };
  EXPECT_EQ(xyz(a.output), xyz(b.output));
  EXPECT_NE(b.output.find("(emitter)"), std::string::npos) << b.output;
  // Without the header it is read as a reflectance, and one above 1 is named as such.
  std::string headless = d65;
  headless.erase(headless.find("# kind: illuminant\n"), std::string("# kind: illuminant\n").size());
  CommandResult c = runPrisme("spectrum " + write("headless.spd", headless));
  EXPECT_NE(c.output.find("above the 1 a reflectance can reach"), std::string::npos) << c.output;
}

// A light with nothing at the representation's wavelengths has no white to divide by.
TEST_F(Cli, SpectrumOfALightInvisibleToTheRepresentationIsAnErrorNotNaN) {
  CommandResult r = runPrisme("spectrum blacklight_365 -r meyer");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("blacklight_365 has no luminance through meyer"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("XYZ"), std::string::npos) << r.output;  // no figures of NaN
}

// prisme spectrum applies a scene's energy check to a BFC file, so a file it prints without
// an error is one a scene accepts.
TEST_F(Cli, SpectrumRefusesABfcMatrixThatCreatesEnergyAsASceneWould) {
  std::ifstream in(std::string(PRISME_SOURCE_DIR) + "/spectra/bispectral/CIBA12.BFC");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CommandResult ok = runPrisme("spectrum " + write("ok.BFC", text));
  EXPECT_EQ(ok.exitCode, 0) << ok.output;
  // Its table depends on no light: an illuminant would be ignored, so it is refused.
  CommandResult lit = runPrisme("spectrum ciba12 -i a");
  EXPECT_NE(lit.exitCode, 0);
  EXPECT_NE(lit.output.find("--illuminant does not apply to a reradiation matrix"),
            std::string::npos)
      << lit.output;
  // Every value of the 550 nm emission row times 40: far more out than in.
  std::istringstream lines(text);
  std::string line, scaled;
  while (std::getline(lines, line)) {
    if (line.rfind("550", 0) == 0) {
      std::istringstream fields(line);
      std::string field;
      fields >> field;
      std::string row = field;
      while (fields >> field) {
        row += ' ';
        row += std::to_string(std::stod(field) * 40.0);
      }
      line = row + "\r";
    }
    scaled += line + "\n";
  }
  std::string bad = write("bad.BFC", scaled);
  CommandResult r = runPrisme("spectrum " + bad);
  EXPECT_NE(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("times the energy it receives"), std::string::npos) << r.output;
  std::string scene = kTinyScene;
  scene.replace(scene.find(R"({"type": "lambert", "kd": 0.5})"),
                std::string(R"({"type": "lambert", "kd": 0.5})").size(),
                R"({"type": "fluorescent", "matrix": "bad.BFC"})");
  CommandResult render =
      runPrisme("render " + write("bad.json", scene) + " -q -o " + (dir_ / "bad.exr").string());
  EXPECT_NE(render.exitCode, 0);
  EXPECT_NE(render.output.find("times the energy it receives"), std::string::npos) << render.output;
}

// Values a column cannot hold are printed as numbers, not as thirty digits.
TEST_F(Cli, SpectrumOfHugeValuesPrintsShortNumbers) {
  CommandResult r = runPrisme("spectrum " + write("huge.spd", "400 1e30\n500 1e30\n"));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("XYZ           9.50466e+29 1e+30 1.08896e+30"), std::string::npos)
      << r.output;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);)
    for (const char* row : {"XYZ ", "xyY ", "CIELAB ", "linear sRGB "})
      if (line.rfind(row, 0) == 0) EXPECT_LT(line.size(), 120u) << line;
}

// A name longer than the file system allows is an unknown spectrum, not an uncaught
// filesystem_error.
TEST_F(Cli, SpectrumNameTooLongForAFileIsAnUnknownSpectrum) {
  CommandResult r = runPrisme("spectrum " + std::string(5000, 'x'));
  EXPECT_EQ(r.exitCode, 1) << r.output.substr(0, 200);
  EXPECT_NE(r.output.find("prisme: error: unknown spectrum 'xxx"), std::string::npos)
      << r.output.substr(0, 200);
}

// A texture is an input like the scene file: a render named after it is refused before
// anything is written, and the texture is untouched.
TEST_F(Cli, AnOutputNamedAfterATextureTheSceneReadsIsRefused) {
  const std::uint8_t texels[4 * 3] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
  const std::string texture = (dir_ / "wood.png").string();
  prisme::writePng8(texture, texels, 2, 2);
  const std::string before = read(texture);
  std::string text = kTinyScene;
  text.replace(text.find("\"kd\": 0.5"), 9, "\"kd\": {\"texture\": \"wood.png\"}");
  std::string scene = write("scene.json", text);
  for (const std::string& args :
       {std::string("-o ") + (dir_ / "wood.exr").string(), "-o " + texture,
        "-o " + (dir_ / "image.exr").string() + " --png " + texture}) {
    CommandResult r = runPrisme("render " + scene + " -q " + args);
    EXPECT_NE(r.exitCode, 0) << args << ": " << r.output;
    EXPECT_NE(r.output.find("would overwrite the input '" + texture + "'"), std::string::npos)
        << args << ": " << r.output;
    EXPECT_EQ(read(texture), before) << args;
    EXPECT_FALSE(fs::exists(dir_ / "wood.exr"));
    EXPECT_FALSE(fs::exists(dir_ / "image.exr"));
  }
}

// The cluster's tasks render the .pbrt themselves; slurm-script reads it for its sample count
// (6 here, which cannot be cut into 8 sample ranges) and refers to it in the script.
TEST_F(Cli, SlurmScriptReadsAPbrtSceneForItsSampleCount) {
  std::string scene = write("scene.pbrt",
                            "LookAt 0 0 -5 0 0 0 0 1 0\nCamera \"perspective\"\n"
                            "Sampler \"halton\" \"integer pixelsamples\" 6\nWorldBegin\n"
                            "LightSource \"point\" \"point3 from\" [0 3 -3] \"rgb I\" [5 5 5]\n"
                            "Shape \"sphere\"\n");
  std::string out = (dir_ / "merged.exr").string();
  CommandResult ok = runPrisme("slurm-script " + scene + " --shards 2 -o " + out);
  EXPECT_EQ(ok.exitCode, 0) << ok.output;
  EXPECT_NE(ok.output.find("render '" + fs::absolute(scene).lexically_normal().string() + "'"),
            std::string::npos)
      << ok.output;
  CommandResult refused =
      runPrisme("slurm-script " + scene + " --shards 8 --shard-by samples -o " + out);
  EXPECT_NE(refused.exitCode, 0);
  EXPECT_NE(refused.output.find("6 samples per pixel cannot be cut into 8"), std::string::npos)
      << refused.output;
  EXPECT_FALSE(fs::exists(out));
}

// The script is bash run on a submit host: no part of a path may run as code there, and
// what the tasks would refuse is refused before anything is submitted.
TEST_F(Cli, SlurmScriptQuotesEveryPathAndRefusesWhatTheTasksWouldRefuse) {
  std::string wide = kTinyScene;  // two 16x16 tiles, so two tile shards
  wide.replace(wide.find("[16, 12]"), 8, "[32, 16]");
  std::string scene = write("wide.json", wide);
  const std::string hostile = (dir_ / "x$(touch INJECTED).exr").string();
  CommandResult ok =
      runPrisme("slurm-script " + scene + " --shards 2 --parts-dir " + (dir_ / "parts").string() +
                " -o '" + hostile + "' > " + (dir_ / "submit.sh").string());
  ASSERT_EQ(ok.exitCode, 0) << ok.output;
  // sbatch stands in for Slurm: it runs each job script at once, as task 0 of 1.
  fs::create_directories(dir_ / "bin");
  write("bin/sbatch",
        "#!/usr/bin/env bash\nfor a; do f=$a; done\n"
        "SLURM_ARRAY_TASK_ID=0 bash \"$f\" >/dev/null 2>&1 || true\necho 7\n");
  fs::permissions(dir_ / "bin/sbatch", fs::perms::owner_all);
  CommandResult run = runShell("cd " + dir_.string() + " && PATH=" + (dir_ / "bin").string() +
                               ":$PATH bash submit.sh");
  EXPECT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find(hostile), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir_ / "INJECTED")) << run.output;
  EXPECT_TRUE(fs::exists(dir_ / "parts" / "shards.sbatch"));
  EXPECT_TRUE(fs::exists(dir_ / "parts" / "merge.sbatch"));

  const std::string out = (dir_ / "merged.exr").string();
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--spectral -r rgb", "--spectral needs a full:STEP representation"},
           {"--shards 3", "image has 2 tiles of 16x16, so 1 tasks would have nothing to render"},
           {"--parts-dir '" + (dir_ / "two words").string() + "'", "a #SBATCH line cannot hold"},
           {"--partition 'a b'", "--partition 'a b': a #SBATCH line cannot hold"},
           {"--parts-dir /dev/null", "--parts-dir '/dev/null': it exists and is not a directory"},
           // A line of its own equal to the here-document's delimiter would end the job
           // script, and what followed it would run on the submit host.
           {"--prisme '/x\nPRISME_SHARDS\necho INJECTED'",
            "--prisme '/x\nPRISME_SHARDS\necho INJECTED': the job scripts cannot hold a path with "
            "a line break"}}) {
    CommandResult r = runPrisme("slurm-script " + scene + " " + args + " -o " + out);
    EXPECT_NE(r.exitCode, 0) << args;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << ": " << r.output;
  }
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

// Inside a white sphere of albedo a with a point light of intensity I at its centre, every
// wall point gets E = I / r^2 directly and the interreflection sums to L = (a / pi) E / (1 - a).
// The plan's own choice must simulate it (it chose the local model and gave the direct half).
TEST_F(Cli, TheDefaultPlanInsideASphereGivesItsClosedFormRadiance) {
  std::string scene = write("inside.json", R"({
  "camera": {"position": [0, 0, 0], "direction": [0.3, 0.2, 1], "fov": 60, "resolution": [8, 8]},
  "render": {"spp": 64, "max_depth": 16},
  "materials": {"w": {"type": "lambert", "kd": 0.5}},
  "shapes": [{"type": "sphere", "radius": 1, "material": "w"}],
  "lights": [{"type": "point", "position": [0, 0, 0], "intensity": 1}]})");
  std::string exr = (dir_ / "inside.exr").string();
  CommandResult r = runPrisme("render " + scene + " -q --no-png --xyz -r rgb -o " + exr);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  prisme::ExrImage img = prisme::readExr(exr);
  const auto y = std::find(img.channelNames.begin(), img.channelNames.end(), "Y");
  ASSERT_NE(y, img.channelNames.end());
  const std::vector<float>& Y = img.channels[static_cast<size_t>(y - img.channelNames.begin())];
  double mean = 0.0;
  for (float v : Y) mean += v;
  mean /= double(Y.size());
  EXPECT_NEAR(mean, 0.5 / M_PI / (1.0 - 0.5), 0.01 * 0.3183) << r.output;
}

TEST_F(Cli, IntegratorOptionOverridesTheSceneAndRejectsUnknownNamesWithASuggestion) {
  std::string scene = write("tiny.json", kTinyScene);
  std::string exr = (dir_ / "local.exr").string();
  CommandResult r = runPrisme("render " + scene + " -q --no-png --integrator local -o " + exr);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find(", local) in "), std::string::npos) << r.output;
  EXPECT_EQ(prisme::readExr(exr).stringAttributes.at("prisme:integrator"), "local");

  std::string out = (dir_ / "out").string();
  fs::create_directories(out);
  CommandResult bad = runPrisme("render " + scene + " -q --integrator whited -o " + out + "/x.exr");
  EXPECT_NE(bad.exitCode, 0) << bad.output;
  EXPECT_NE(bad.output.find("did you mean 'whitted'?"), std::string::npos) << bad.output;
  EXPECT_TRUE(fs::is_empty(out));
}

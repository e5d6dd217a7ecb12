// Sharded renders end to end (prisme render --shard, prisme merge, prisme status): tile parts
// merge into the single-process image bit for bit, sample-range parts within one float ulp
// (image/render_parts.h states the bound), and every set that does not make one render is
// refused with a message naming the file, leaving no output behind.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "../support/run_command.h"
#include "image/exr_io.h"

namespace fs = std::filesystem;

namespace {

using prisme::testing::CommandResult;
using prisme::testing::runPrisme;

// 70x37: 5x3 tiles of 16 pixels, the last column and row of tiles cut short. Glossy and
// diffuse spheres under an environment and a small area light, so paths bounce and the
// light sampler, the BSDF sampler and hero's wavelengths all draw numbers.
const char* kScene = R"({
  "camera": {"position": [0, 0.3, -4], "look_at": [0, 0, 0], "fov": 40, "resolution": [70, 37]},
  "render": {"spp": 6, "max_depth": 3},
  "materials": {
    "grey": {"type": "lambert", "kd": 0.5},
    "gold": {"type": "cook_torrance", "kd": 0, "ks": 1, "roughness": 0.2, "fresnel": "conductor", "metal": "gold"}
  },
  "shapes": [
    {"type": "sphere", "center": [-0.7, 0, 0], "radius": 0.6, "material": "grey"},
    {"type": "sphere", "center": [0.7, 0, 0], "radius": 0.6, "material": "gold"},
    {"type": "sphere", "center": [0, 2, -1], "radius": 0.3, "emission": {"spectrum": "d65", "scale": 5}}
  ],
  "lights": [{"type": "environment", "radiance": "d65"}]
})";

class ShardMerge : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("prisme_shards_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    scene_ = (dir_ / "scene.json").string();
    std::ofstream(scene_) << kScene;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Renders and expects success.
  void render(const std::string& args, const std::string& out) {
    CommandResult r = runPrisme("render " + scene_ + " -q " + args + " -o " + path(out));
    ASSERT_EQ(r.exitCode, 0) << r.output;
  }
  // Renders the N parts of `kind` into part-I.exr and returns their paths, space separated.
  std::string renderParts(int n, const std::string& kind, const std::string& args = "",
                          const std::string& prefix = "part") {
    std::string list;
    for (int i = 0; i < n; ++i) {
      const std::string name = prefix + "-" + std::to_string(i) + ".exr";
      render(
          args + " --shard " + std::to_string(i) + "/" + std::to_string(n) + " --shard-by " + kind,
          name);
      list += ' ';  // appended piecewise: " " + path(name) trips GCC 12's false -Wrestrict
      list += path(name);
    }
    return list;
  }
  CommandResult merge(const std::string& parts, const std::string& out,
                      const std::string& extra = "") {
    return runPrisme("merge" + parts + " -o " + path(out) + " " + extra);
  }

  fs::path dir_;
  std::string scene_;
};

// Every float channel of a and b, bit for bit; the two name the same channels.
void expectBitIdentical(const prisme::ExrImage& a, const prisme::ExrImage& b) {
  ASSERT_EQ(a.channelNames, b.channelNames);
  ASSERT_EQ(a.width, b.width);
  for (size_t c = 0; c < a.channels.size(); ++c)
    EXPECT_EQ(std::memcmp(a.channels[c].data(), b.channels[c].data(),
                          a.channels[c].size() * sizeof(float)),
              0)
        << "channel " << a.channelNames[c] << " differs";
}

// Every value within one float ulp of the other; returns the fraction exactly equal.
double expectWithinOneUlp(const prisme::ExrImage& a, const prisme::ExrImage& b) {
  EXPECT_EQ(a.channelNames, b.channelNames);
  size_t equal = 0, total = 0;
  for (size_t c = 0; c < a.channels.size(); ++c)
    for (size_t i = 0; i < a.channels[c].size(); ++i) {
      const float x = a.channels[c][i], y = b.channels[c][i];
      const float ulp = std::nextafter(std::max(std::abs(x), std::abs(y)), INFINITY) -
                        std::max(std::abs(x), std::abs(y));
      EXPECT_LE(std::abs(x - y), ulp) << a.channelNames[c] << " pixel " << i;
      equal += x == y;
      ++total;
    }
  return static_cast<double>(equal) / static_cast<double>(total);
}

std::string attribute(const prisme::ExrImage& image, const std::string& name) {
  auto it = image.stringAttributes.find(name);
  return it == image.stringAttributes.end() ? "" : it->second;
}

TEST_F(ShardMerge, TileShardsMergeBitForBitForOneTwoThreeAndSevenShards) {
  render("--repr hero:4", "single.exr");
  const prisme::ExrImage single = prisme::readExr(path("single.exr"));
  for (int n : {1, 2, 3, 7}) {
    std::string prefix = "n";  // built piecewise: GCC 12's false -Wrestrict (PR 105329)
    prefix += std::to_string(n);
    const std::string parts = renderParts(n, "tiles", "--repr hero:4", prefix);
    const std::string out = prefix + "-merged.exr";
    CommandResult r = merge(parts, out);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    expectBitIdentical(prisme::readExr(path(out)), single);
  }
}

TEST_F(ShardMerge, SpectralAndXyzChannelsMergeBitForBit) {
  render("--repr full:10 --spectral --xyz", "single.exr");
  const std::string parts = renderParts(3, "tiles", "--repr full:10 --spectral --xyz");
  ASSERT_EQ(merge(parts, "merged.exr").exitCode, 0);
  const prisme::ExrImage merged = prisme::readExr(path("merged.exr"));
  EXPECT_GE(merged.findChannel("X"), 0);
  EXPECT_GT(merged.channelNames.size(), 30u);  // R, G, B, X, Y, Z and the spectral bins
  expectBitIdentical(merged, prisme::readExr(path("single.exr")));
}

TEST_F(ShardMerge, SampleRangeShardsMergeWithinOneFloatUlp) {
  render("--repr hero:4 --spp 9", "single.exr");
  const std::string parts = renderParts(3, "samples", "--repr hero:4 --spp 9");
  ASSERT_EQ(merge(parts, "merged.exr").exitCode, 0);
  const prisme::ExrImage merged = prisme::readExr(path("merged.exr"));
  // The bound of render_parts.h; exact equality is the rule, not the exception.
  EXPECT_GT(expectWithinOneUlp(merged, prisme::readExr(path("single.exr"))), 0.99);
  EXPECT_EQ(attribute(merged, "prisme:spp"), "9");
}

TEST_F(ShardMerge, SampleRangesRefineAnEarlierSetToMoreSamples) {
  // First 4 spp in two parts, later 4 more as shards 2/4 and 3/4 of an 8 spp render: the
  // sample indices 0-2, 2-4, 4-6, 6-8 make the 8 spp render.
  render("--repr hero:4 --spp 8", "single.exr");
  std::string parts = renderParts(2, "samples", "--repr hero:4 --spp 4", "early");
  for (int i : {2, 3}) {
    const std::string name = "late-" + std::to_string(i) + ".exr";
    render("--repr hero:4 --spp 8 --shard-by samples --shard " + std::to_string(i) + "/4", name);
    parts += " " + path(name);
  }
  CommandResult r = merge(parts, "merged.exr");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_GT(
      expectWithinOneUlp(prisme::readExr(path("merged.exr")), prisme::readExr(path("single.exr"))),
      0.99);
}

TEST_F(ShardMerge, ATilePartHoldsOnlyItsOwnTiles) {
  renderParts(7, "tiles");  // 15 tiles: parts 0 ... 6 hold 3, 2, 2, 2, 2, 2, 2 of them
  const prisme::ExrImage part0 = prisme::readExr(path("part-0.exr"));
  EXPECT_EQ(part0.width, 3 * 16);
  EXPECT_EQ(part0.height, 16);
  EXPECT_EQ(prisme::readExr(path("part-6.exr")).width, 2 * 16);
  EXPECT_EQ(attribute(part0, "prisme:partImageSize"), "70x37");
}

TEST_F(ShardMerge, MergingAgainGivesTheSameFile) {
  const std::string parts = renderParts(2, "tiles");
  ASSERT_EQ(merge(parts, "a.exr", "--no-png").exitCode, 0);
  ASSERT_EQ(merge(parts, "b.exr", "--no-png").exitCode, 0);
  std::ifstream a(path("a.exr"), std::ios::binary), b(path("b.exr"), std::ios::binary);
  EXPECT_TRUE(std::equal(std::istreambuf_iterator<char>(a), {}, std::istreambuf_iterator<char>(b)));
}

TEST_F(ShardMerge, AMissingPartIsNamedAndNothingIsWritten) {
  renderParts(3, "tiles");
  CommandResult r = merge(" " + path("part-0.exr") + " " + path("part-2.exr"), "merged.exr");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("tile shard 1/3 missing"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("merged.exr")));
  EXPECT_FALSE(fs::exists(path("merged.png")));

  // The same set with a gap in the sample indices names the range.
  renderParts(3, "samples", "--spp 9", "s");
  r = merge(" " + path("s-0.exr") + " " + path("s-2.exr"), "merged.exr");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("samples 3-6"), std::string::npos) << r.output;
}

// As for render: a non-finite exposure would make a black PNG, a huge one a white one.
TEST_F(ShardMerge, AnExposureThatIsNotAFiniteNumberOfStopsInRangeIsRefused) {
  renderParts(2, "tiles");
  std::string parts = std::string(" ") + path("part-0.exr");
  parts += ' ';
  parts += path("part-1.exr");
  for (const char* exposure : {"nan", "inf", "1000"}) {
    CommandResult r = merge(parts, "merged.exr", std::string("--exposure ") + exposure);
    EXPECT_NE(r.exitCode, 0) << exposure;
    EXPECT_NE(r.output.find("--exposure"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("merged.exr"))) << exposure;
  }
}

TEST_F(ShardMerge, APartialMergeSaysSoInItsHeaderAndLeavesMissingTilesBlack) {
  renderParts(2, "tiles");
  CommandResult r = merge(" " + path("part-0.exr"), "merged.exr", "--partial");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("partial merge"), std::string::npos) << r.output;
  const prisme::ExrImage merged = prisme::readExr(path("merged.exr"));
  EXPECT_NE(attribute(merged, "prisme:partial").find("tile shard 1/2"), std::string::npos);
  const int g = merged.findChannel("G");
  // Tile 1 (pixels 16-31 of the first row) belongs to shard 1; tile 0 to shard 0.
  EXPECT_EQ(merged.channels[g][20], 0.0f);
  EXPECT_GT(merged.channels[g][5 * 70 + 5], 0.0f);
}

TEST_F(ShardMerge, PartsOfDifferentRendersAreRefusedNamingFileAndSetting) {
  render("--shard 0/2", "a.exr");
  render("--shard 1/2 --seed 7", "b.exr");
  CommandResult r = merge(" " + path("a.exr") + " " + path("b.exr"), "merged.exr");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("b.exr"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("seed"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("merged.exr")));

  render("--shard 1/2 --repr rgb", "c.exr");
  r = merge(" " + path("a.exr") + " " + path("c.exr"), "merged.exr");
  EXPECT_NE(r.output.find("representation"), std::string::npos) << r.output;

  render("--shard 1/3", "d.exr");
  r = merge(" " + path("a.exr") + " " + path("d.exr"), "merged.exr");
  EXPECT_NE(r.output.find("shard count"), std::string::npos) << r.output;

  render("--shard 1/2 --shard-by samples", "e.exr");
  r = merge(" " + path("a.exr") + " " + path("e.exr"), "merged.exr");
  EXPECT_NE(r.output.find("way of sharding"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("merged.exr")));
}

TEST_F(ShardMerge, OverlappingPartsAreRefused) {
  renderParts(2, "tiles");
  fs::copy_file(path("part-0.exr"), path("again.exr"));
  CommandResult r = merge(
      " " + path("part-0.exr") + " " + path("part-1.exr") + " " + path("again.exr"), "merged.exr");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("again.exr"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("overlap"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("merged.exr")));
}

TEST_F(ShardMerge, CorruptAndForeignFilesAreRefusedNamingTheFile) {
  renderParts(2, "tiles");
  // Cut short: OpenEXR cannot read it.
  {
    std::ifstream in(path("part-1.exr"), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(path("cut.exr"), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  CommandResult r = merge(" " + path("part-0.exr") + " " + path("cut.exr"), "merged.exr");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("cut.exr"), std::string::npos) << r.output;
  // A finished render is not a part.
  render("", "whole.exr");
  r = merge(" " + path("part-0.exr") + " " + path("whole.exr"), "merged.exr");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("whole.exr': not a part of a sharded render"), std::string::npos)
      << r.output;
  // More samples in a pixel than the part drew, and samples beyond the image's edge: part 0
  // of 2 holds tiles 0, 2, 4, ... side by side; its third (tile 4, x 64-79) has x 70-79
  // beyond the 70-pixel-wide image, strip pixels 38-47 of each row.
  const auto edited = [&](size_t pixel, uint32_t kept) {
    prisme::ExrImage bad = prisme::readExr(path("part-0.exr"));
    for (size_t c = 0; c < bad.uintChannelNames.size(); ++c)
      if (bad.uintChannelNames[c] == "prisme.resume.kept") bad.uintChannels[c][pixel] = kept;
    prisme::writeExr(path("edited.exr"), bad);
    return merge(" " + path("edited.exr") + " " + path("part-1.exr"), "merged.exr");
  };
  r = edited(20, 1000);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("edited.exr': corrupt sums at pixel (20, 0)"), std::string::npos)
      << r.output;
  r = edited(40, 1);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("pixel (40, 0) of the part has samples but lies beyond the image"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(path("merged.exr")));
}

TEST_F(ShardMerge, StatusCountsTheSamplesDoneAndNamesWhatIsMissing) {
  renderParts(4, "samples", "--spp 8");
  // Exit status 3: the set is readable but incomplete, so a script can wait for it.
  CommandResult r = runPrisme("status " + path("part-0.exr") + " " + path("part-3.exr"));
  EXPECT_EQ(r.exitCode, 3) << r.output;
  EXPECT_NE(r.output.find("50.0 % of the samples"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("missing: samples 2-6"), std::string::npos) << r.output;
  CommandResult all = runPrisme("status " + path("part-0.exr") + " " + path("part-1.exr") + " " +
                                path("part-2.exr") + " " + path("part-3.exr"));
  EXPECT_EQ(all.exitCode, 0) << all.output;
  EXPECT_NE(all.output.find("complete"), std::string::npos) << all.output;
}

TEST_F(ShardMerge, ShardOptionsThatCannotWorkAreRefusedBeforeRendering) {
  const auto refused = [&](const std::string& args, const std::string& message) {
    CommandResult r = runPrisme("render " + scene_ + " -q " + args);
    EXPECT_NE(r.exitCode, 0) << args;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  };
  refused("--shard 3/3 -o " + path("x.exr"), "I must be between 0 and N-1 = 2");
  refused("--shard two -o " + path("x.exr"), "--shard 'two'");
  refused("--shard 0/8 --shard-by samples --spp 4 -o " + path("x.exr"),
          "cannot be cut into 8 non-empty ranges");
  refused("--shard 0/2 -o " + path("x.png"), "names a PNG");
  refused("--shard-by samples -o " + path("x.exr"), "--shard");
  EXPECT_FALSE(fs::exists(dir_ / "x.exr"));
}

}  // namespace

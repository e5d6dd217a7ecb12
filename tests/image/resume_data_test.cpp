// What a resumed or sharded render must have been rendered from: the scene file and every
// file it reads, by content.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "core/input_files.h"
#include "image/resume_data.h"

namespace fs = std::filesystem;

namespace prisme {
namespace {

class SceneDigest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("prisme_digest_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

TEST_F(SceneDigest, ASceneWithoutInputsIsDigestedAsItsFileAlone) {
  const fs::path scene = write("s.json", "{}");
  EXPECT_EQ(sceneDigest(scene.string(), {}), fileDigest(scene.string()));
  EXPECT_EQ(fileDigest(write("empty", "").string()), "cbf29ce484222325");  // FNV-1a basis
  EXPECT_EQ(fileDigest(write("a", "a").string()), "af63dc4c8601ec8c");     // published vector
}

TEST_F(SceneDigest, EditingAFileTheSceneReadsChangesTheDigest) {
  const fs::path scene = write("s.json", "{\"light\": \"lamp.spd\"}");
  const fs::path lamp = write("lamp.spd", "400 1\n700 1\n");
  const std::string before = sceneDigest(scene.string(), {lamp});
  EXPECT_NE(before, fileDigest(scene.string()));
  EXPECT_EQ(sceneDigest(scene.string(), {lamp}), before);  // deterministic
  write("lamp.spd", "400 5\n700 5\n");
  EXPECT_NE(sceneDigest(scene.string(), {lamp}), before);
}

// Each file's size goes in before its bytes: moving a byte from one file to the next, or
// deleting a file, is a different set of inputs.
TEST_F(SceneDigest, BytesMovedBetweenFilesOrAFileRemovedChangeTheDigest) {
  const fs::path a = write("a", "ab"), b = write("b", "c");
  const std::string split = contentDigest({a, b});
  write("a", "a");
  write("b", "bc");
  EXPECT_NE(contentDigest({a, b}), split);
  const std::string present = contentDigest({a, b});
  fs::remove(b);
  EXPECT_NE(contentDigest({a, b}), present);
  write("b", "");
  EXPECT_NE(contentDigest({a, b}), contentDigest({a, dir_ / "absent"}));
  EXPECT_EQ(contentDigest({}), "");
}

// A damaged attribute is named in the error: std::stoull's bare "stoull" once reached users.
TEST(ResumeData, DamagedCountsAndSeedsAreNamedErrors) {
  FilmSums sums(2, 2, 0);
  sums.sppDone = 4;
  ExrImage image;
  image.width = image.height = 2;
  image.stringAttributes["prisme:seed"] = "7";
  addResumeData(image, sums, 8, "digest");
  ResumeHeader header;
  EXPECT_EQ(readResumeData(image, "r.exr", header).sppDone, 4);
  EXPECT_EQ(header.seed, "7");
  const std::pair<const char*, const char*> damaged[] = {
      {"prisme:nonFiniteSamples", "x"},
      {"prisme:nonFiniteSamples", "99999999999999999999"},
      {"prisme:nonFiniteSamples", "-1"},
      {"prisme:seed", "x"},
      {"prisme:seed", ""},
      {"prisme:spp", "1e99"},
      {"prisme:sppTarget", "8 spp"}};
  for (const auto& [name, value] : damaged) {
    ExrImage bad = image;
    bad.stringAttributes[name] = value;
    try {
      readResumeData(bad, "r.exr", header);
      ADD_FAILURE() << name << " = '" << value << "' was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'r.exr': the attribute ") + name),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(InputFileCollector, CollectsWhatIsRecordedWhileItLivesEvenIfRecordedBefore) {
  const fs::path early = "/collector-test/early.spd", late = "/collector-test/late.spd";
  recordInputFile(early);
  std::vector<fs::path> seen;
  {
    InputFileCollector c;
    recordInputFile(late);
    recordInputFile(early);
    recordInputFile(late);
    seen = c.files();
  }
  EXPECT_EQ(seen, (std::vector<fs::path>{late, early}));
  InputFileCollector after;
  EXPECT_TRUE(after.files().empty());
}

}  // namespace
}  // namespace prisme

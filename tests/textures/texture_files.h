#pragma once
// Texture files for the tests, written with OpenImageIO (the image module) into a fresh
// directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "textures/image_codec.h"

namespace prisme::testing {

// A directory of its own per test, under the system temp directory.
inline std::filesystem::path textureTestDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      (std::string("prisme_tex_") + info->test_suite_name() + "_" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// `values`: width * height * channels, top row first (as files store them). `type`: Uint8
// values are given in [0, 255], Float or Half ones as they are.
inline void writeImage(const std::filesystem::path& path, int width, int height, int channels,
                       const std::vector<float>& values, StoredAs type) {
  std::string error;
  ASSERT_TRUE(imageCodec().write(path.string(), width, height, channels, values, type, error))
      << error;
}

}  // namespace prisme::testing

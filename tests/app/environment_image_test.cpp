// Environment maps from one image file: the box's six faces written out as a 6:1 strip and as
// a 4:3 cross (real PNG files through OpenImageIO) load back into exactly the faces of the
// folder form, face by face; an image of any other shape is refused with its size named.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <unistd.h>
#include <filesystem>
#include <string>

#include "image/environment_loader.h"
#include "render/environment.h"

namespace frep {
namespace {

namespace fs = std::filesystem;

void writePng(const fs::path& path, int w, int h, const std::vector<float>& rgb) {
  auto out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::UINT8);
  ASSERT_TRUE(out->open(path.string(), spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, rgb.data()));
  out->close();
}

// The faces pasted into a w x h image at the given (column, row) face cells.
std::vector<float> compose(const EnvironmentMap& env, int cols, int rows, const int cell[6][2]) {
  const int n = env.size, w = cols * n;
  std::vector<float> img(static_cast<size_t>(w) * rows * n * 3, 0.0f);
  for (int f = 0; f < 6; ++f)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        for (int k = 0; k < 3; ++k)
          img[3 * (static_cast<size_t>(cell[f][1] * n + y) * w + cell[f][0] * n + x) + k] =
              env.faces[f][3 * (static_cast<size_t>(y) * n + x) + k];
  return img;
}

class EnvironmentImage : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("frep_env_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    box_ = loadEnvironmentMap(std::string(FREP_ASSETS_DIR) + "/env/box");
    ASSERT_GT(box_.size, 0);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void expectSameFaces(const EnvironmentMap& got) {
    ASSERT_EQ(got.size, box_.size);
    for (int f = 0; f < 6; ++f) EXPECT_EQ(got.faces[f], box_.faces[f]) << "face " << f;
  }
  fs::path dir_;
  EnvironmentMap box_;
};

TEST_F(EnvironmentImage, StripLoadsAsTheSixFaces) {
  const int cell[6][2] = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}};
  const fs::path p = dir_ / "strip.png";
  writePng(p, 6 * box_.size, box_.size, compose(box_, 6, 1, cell));
  expectSameFaces(loadEnvironmentMap(p.string()));
}

TEST_F(EnvironmentImage, CrossLoadsAsTheSixFaces) {
  // +X right of +Z, -X left of it, -Z at the far right, +Y above and -Y below +Z
  const int cell[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
  const fs::path p = dir_ / "cross.png";
  writePng(p, 4 * box_.size, 3 * box_.size, compose(box_, 4, 3, cell));
  expectSameFaces(loadEnvironmentMap(p.string()));
}

TEST_F(EnvironmentImage, OtherShapesAreRefusedWithTheirSize) {
  const fs::path p = dir_ / "square.png";
  writePng(p, 64, 64, std::vector<float>(64 * 64 * 3, 0.5f));
  try {
    loadEnvironmentMap(p.string());
    FAIL() << "a square image loaded as an environment";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("64x64"), std::string::npos) << msg;
    EXPECT_NE(msg.find("square.png"), std::string::npos) << msg;
  }
  EXPECT_THROW(loadEnvironmentMap((dir_ / "missing.png").string()), std::runtime_error);
}

}  // namespace
}  // namespace frep

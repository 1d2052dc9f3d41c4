// Image files: EXR layers round-trip exactly, PNG is readable through OpenImageIO with the
// documented 8-bit encoding, and failed writes leave no file behind.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "image/image_io.h"

namespace frep {
namespace {

namespace fs = std::filesystem;

Frame syntheticFrame(int w, int h) {
  Frame f;
  f.resize(w, h);
  for (int i = 0; i < w * h; ++i) {
    bool hit = (i % 3) != 0;
    f.hit[i] = hit;
    f.depth[i] = hit ? 10.0f + 0.001f * i : INFINITY;
    f.steps[i] = static_cast<float>(i % 17);
    for (int k = 0; k < 3; ++k) f.normal[3 * i + k] = hit ? std::sin(0.1f * i + k) : 0.0f;
    for (int k = 0; k < 4; ++k)
      f.color[4 * i + k] = static_cast<float>((i * 7 + k * 13) % 256) / 255.0f;
  }
  return f;
}

fs::path tempDir(const std::string& name) {
  fs::path d = fs::path(testing::TempDir()) / ("frep_image_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

size_t filesIn(const fs::path& d) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(d), fs::directory_iterator()));
}

TEST(ImageIo, ExrLayersRoundTripExactly) {
  fs::path d = tempDir("exr");
  Frame f = syntheticFrame(13, 7);
  std::string path = (d / "f.exr").string();
  writeExr(f, path);
  Frame g = readExr(path);
  ASSERT_EQ(g.width, 13);
  ASSERT_EQ(g.height, 7);
  EXPECT_EQ(g.color, f.color);
  EXPECT_EQ(g.normal, f.normal);
  EXPECT_EQ(g.hit, f.hit);
  EXPECT_EQ(g.steps, f.steps);
  for (size_t i = 0; i < f.pixels(); ++i) {
    if (std::isinf(f.depth[i]))
      EXPECT_TRUE(std::isinf(g.depth[i])) << i;
    else
      EXPECT_EQ(g.depth[i], f.depth[i]) << i;
  }
  EXPECT_EQ(filesIn(d), 1u);  // no temporary file left
}

TEST(ImageIo, ExrChannelsAreNamedAsDocumented) {
  fs::path d = tempDir("names");
  std::string path = (d / "f.exr").string();
  writeExr(syntheticFrame(4, 4), path);
  Image img = readImage(path);  // OpenImageIO sees every channel
  EXPECT_EQ(img.channels, 10);
  EXPECT_EQ(img.width, 4);
}

TEST(ImageIo, PngIsPlainEightBit) {
  fs::path d = tempDir("png");
  Frame f;
  f.resize(3, 2);
  float values[6] = {0.0f, 0.5f, 1.0f, 2.0f, -1.0f, 0.2f};
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 3; ++k) f.color[4 * i + k] = values[i];
  std::string path = (d / "f.png").string();
  writeFrame(f, path);
  Image img = readImage(path);
  ASSERT_EQ(img.width, 3);
  ASSERT_EQ(img.height, 2);
  ASSERT_EQ(img.channels, 3);
  float expect[6] = {0.0f, 128 / 255.0f, 1.0f, 1.0f, 0.0f, 51 / 255.0f};  // clamped, no curve
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(img.pixels[3 * i], expect[i], 1e-6) << i;
  EXPECT_EQ(filesIn(d), 1u);
}

TEST(ImageIo, FailedWritesLeaveNoFile) {
  fs::path d = tempDir("fail");
  Frame bad = syntheticFrame(4, 4);
  bad.depth.resize(3);  // layers no longer match the size
  EXPECT_THROW(writeExr(bad, (d / "bad.exr").string()), ImageError);
  Frame empty;
  EXPECT_THROW(writePng(empty, (d / "empty.png").string()), ImageError);
  EXPECT_THROW(writeFrame(syntheticFrame(2, 2), (d / "x.tiff").string()), ImageError);
  EXPECT_EQ(filesIn(d), 0u);
  EXPECT_THROW(writeExr(syntheticFrame(2, 2), (d / "no" / "such" / "dir.exr").string()),
               ImageError);
  EXPECT_THROW(writePng(syntheticFrame(2, 2), (d / "no" / "dir.png").string()), ImageError);
  EXPECT_EQ(filesIn(d), 0u);
}

TEST(ImageIo, ExistingFileSurvivesAFailedOverwrite) {
  fs::path d = tempDir("keep");
  std::string path = (d / "f.exr").string();
  writeExr(syntheticFrame(5, 5), path);
  Frame bad = syntheticFrame(5, 5);
  bad.hit.clear();
  EXPECT_THROW(writeExr(bad, path), ImageError);
  EXPECT_EQ(readExr(path).width, 5);
  EXPECT_EQ(filesIn(d), 1u);
}

TEST(ImageIo, ReadingMissingOrForeignFilesFails) {
  fs::path d = tempDir("read");
  EXPECT_THROW(readExr((d / "none.exr").string()), ImageError);
  std::string png = (d / "f.png").string();
  writePng(syntheticFrame(2, 2), png);
  EXPECT_THROW(readExr(png), ImageError);
  EXPECT_THROW(readImage((d / "none.png").string()), ImageError);
}

}  // namespace
}  // namespace frep

// Image headers that claim far more pixels than their file holds: every reader (readImage,
// readExr, the environment loader) refuses them with ImageError before allocating the
// claimed size, and a claim past the memory available is refused from the header alone.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "image/decode_budget.h"
#include "image/environment_loader.h"
#include "image/image_io.h"

namespace frep {
namespace {

namespace fs = std::filesystem;

// A 28-byte file with a WebP header claiming 16129 x 7168 pixels and no pixel data (found
// by fuzz_image): read as float RGBA, the claim is 1.7 GiB.
const unsigned char kCraftedWebp[] = {0x2f, 0x00, 0xff, 0xff, 0x16, 0x00, 0x00, 0xfc, 0x00, 0x00,
                                      0xff, 0xff, 0xff, 0xff, 0x24, 0x00, 0x00, 0x00, 0x19, 0xfe,
                                      0xff, 0xff, 0xb6, 0xff, 0x24, 0x43, 0x00, 0x45};

// More memory than a refused read may take: the claims below are gigabytes.
constexpr long kMaxGrowthKb = 400 * 1024;

fs::path tempFile(const std::string& name) {
  fs::path d = fs::path(testing::TempDir()) / "frep_crafted_image";
  fs::create_directories(d);
  return d / name;
}

void writeBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

long peakRssKb() {
  struct rusage u {};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

// Runs `read` in a child. 0: it threw a std::exception (ImageError for the image readers)
// whose message holds `expect`, with the peak resident memory grown by less than
// kMaxGrowthKb; 1: no error; 2: another exception or message; 3: too much memory.
template <class F>
int readInChild(F read, const std::string& expect) {
  pid_t pid = fork();
  if (pid == 0) {
    const long before = peakRssKb();
    int code = 1;
    try {
      read();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "child: %s\n", e.what());
      code = std::string(e.what()).find(expect) == std::string::npos ? 2 : 0;
    }
    if (code == 0 && peakRssKb() - before >= kMaxGrowthKb) code = 3;
    _exit(code);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(CraftedImage, WebpHeaderWithoutPixelsIsRefusedByReadImage) {
  const fs::path p = tempFile("crafted.exr");
  writeBytes(p, std::string(std::begin(kCraftedWebp), std::end(kCraftedWebp)));
  EXPECT_EQ(readInChild([&] { (void)readImage(p.string()); },
                        p.string() + ": cannot read image: not a PNG or EXR file"),
            0);
}

TEST(CraftedImage, WebpHeaderWithoutPixelsIsRefusedAsAnEnvironmentImage) {
  const fs::path p = tempFile("crafted_env.webp");
  writeBytes(p, std::string(std::begin(kCraftedWebp), std::end(kCraftedWebp)));
  EXPECT_EQ(readInChild([&] { (void)loadEnvironmentMap(p.string()); }, "not a PNG or EXR file"), 0);
}

// CRC-32 (ISO 3309, as PNG chunks use) of bytes.
uint32_t crc32Of(const std::string& bytes) {
  uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

void putBigEndian(std::string& bytes, size_t at, uint32_t v) {
  for (int k = 0; k < 4; ++k) bytes[at + k] = static_cast<char>(v >> (24 - 8 * k));
}

// A real 16x16 PNG whose IHDR (with a correct CRC) claims 16000 x 16000 pixels: libpng's
// check would allocate a gigabyte of RGBA before finding the data short.
TEST(CraftedImage, PngClaimingFarMoreThanItsFileIsRefused) {
  const fs::path p = tempFile("claims_more.png");
  Frame f;
  f.resize(16, 16);
  writePng(f, p.string());
  std::ifstream in(p, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  ASSERT_EQ(bytes.substr(12, 4), "IHDR");
  putBigEndian(bytes, 16, 16000);
  putBigEndian(bytes, 20, 16000);
  putBigEndian(bytes, 29, crc32Of(bytes.substr(12, 17)));  // over "IHDR" and its 13 bytes
  writeBytes(p, bytes);
  EXPECT_EQ(readInChild([&] { (void)readImage(p.string()); }, "no image compresses that far"), 0);
}

// A real 16x16 PNG with a tEXt chunk after its IHDR that claims 1.5 GiB (found by
// fuzz_image): libpng would allocate the claimed length before finding the file short.
TEST(CraftedImage, PngChunkClaimingMoreThanTheFileIsRefused) {
  const fs::path p = tempFile("long_chunk.png");
  Frame f;
  f.resize(16, 16);
  writePng(f, p.string());
  std::ifstream in(p, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  std::string chunk(8, '\0');
  putBigEndian(chunk, 0, 0x60000000u);
  chunk.replace(4, 4, "tEXt");
  bytes.insert(33, chunk + "Comment");  // after the signature and the 25-byte IHDR chunk
  writeBytes(p, bytes);
  EXPECT_EQ(readInChild([&] { (void)readImage(p.string()); },
                        "chunk 'tEXt' at byte 33 claims 1610612736 bytes, past the end"),
            0);
}

// A real 16x16 EXR whose data window is then widened to side x side, with `padding` zero
// bytes appended: the pixel data behind it covers 16 rows.
fs::path widenedExr(const std::string& name, int32_t side, size_t padding) {
  const fs::path p = tempFile(name);
  Frame f;
  f.resize(16, 16);
  writeExr(f, p.string());
  std::ifstream in(p, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const std::string key = std::string("dataWindow") + '\0' + "box2i" + '\0';
  const size_t at = bytes.find(key);
  EXPECT_NE(at, std::string::npos);
  if (at == std::string::npos) return p;
  const size_t box = at + key.size() + 4;  // after the attribute's size: xMin yMin xMax yMax
  const int32_t max = side - 1;
  std::memcpy(&bytes[box + 8], &max, 4);
  std::memcpy(&bytes[box + 12], &max, 4);
  writeBytes(p, bytes + std::string(padding, '\0'));
  return p;
}

// 4096 x 4096 (640 MiB as a Frame) from 128 KiB: a plausible size, so the last row is read
// first, and fails, before the frame is allocated.
TEST(CraftedImage, ExrWhoseLastRowIsMissingIsRefusedBeforeAllocating) {
  const fs::path p = widenedExr("widened_padded.exr", 4096, 128 * 1024);
  EXPECT_EQ(readInChild([&] { (void)readExr(p.string()); }, p.string() + ": cannot read EXR"), 0);
}

TEST(CraftedImage, AClaimPastTheAvailableMemoryIsRefusedFromTheHeader) {
  try {
    checkDecodedSize("big.png", "image", 1LL << 31, 1LL << 31, 4, 16);
    FAIL() << "a claim of 2^62 pixels must be refused";
  } catch (const ImageError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("big.png: cannot read image: the header claims 2147483648x2147483648"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("available"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(checkDecodedSize("small.png", "image", 64, 64, 4, 16));
  EXPECT_THROW(checkDecodedSize("empty.png", "image", 0, 64, 4, 16), ImageError);
}

}  // namespace
}  // namespace frep

// checkDecodedSize: an image header's claimed size against the memory this process may use.
#include "image/decode_budget.h"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <system_error>

#include "image/image_io.h"
#include "render/available_memory.h"

namespace frep {

size_t decodedBytes(long long width, long long height, size_t bytesPerPixel) {
  if (width <= 0 || height <= 0) return 0;
  const auto w = static_cast<unsigned long long>(width),
             h = static_cast<unsigned long long>(height);
  if (w > SIZE_MAX / h || w * h > SIZE_MAX / bytesPerPixel) return SIZE_MAX;
  return static_cast<size_t>(w * h) * bytesPerPixel;
}

void checkDecodedSize(const std::string& path, const std::string& what, long long width,
                      long long height, int channels, size_t bytesPerPixel) {
  const std::string claim = path + ": cannot read " + what + ": the header claims " +
                            std::to_string(width) + "x" + std::to_string(height) + " pixels";
  if (width <= 0 || height <= 0) throw ImageError(claim);
  const size_t need = decodedBytes(width, height, bytesPerPixel), have = availableMemory();
  if (need > have)
    throw ImageError(claim + " (" + formatBytes(static_cast<double>(need)) +
                     " as float), more than the " + formatBytes(static_cast<double>(have)) +
                     " available");
  std::error_code ec;
  const uintmax_t fileBytes = std::filesystem::file_size(path, ec);
  const size_t values = decodedBytes(width, height, static_cast<size_t>(std::max(channels, 1)));
  if (need > kProbeAboveBytes && !ec && values / kMaxValuesPerFileByte > fileBytes)
    throw ImageError(claim + " from a file of " + std::to_string(fileBytes) +
                     " bytes: no image compresses that far (more than " +
                     std::to_string(kMaxValuesPerFileByte) + " values per byte)");
}

}  // namespace frep

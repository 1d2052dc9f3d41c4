// The memory an image read may take, checked from its header before any pixel is
// allocated, so that a crafted header (a few bytes claiming a giant image) is refused with a
// clear message instead of exhausting memory. Used by every image reader in image/.
#pragma once

#include <cstddef>
#include <string>

namespace frep {

// Images that claim more float bytes than this must decode their last row before the whole
// image is allocated: a header with no pixels behind it then fails having allocated one row.
constexpr size_t kProbeAboveBytes = size_t{64} << 20;

// Above kProbeAboveBytes, an image must also not claim more than this many 8-bit channel
// values per byte of its file. Deflate (PNG, EXR's ZIP) cannot pass 1032; a real image
// comes nowhere near. Some decoders (WebP's) allocate the whole image before they find that
// the data is missing, so such a claim is refused before any decoder runs.
constexpr size_t kMaxValuesPerFileByte = 4096;

// The bytes `width` x `height` pixels of `bytesPerPixel` take, or SIZE_MAX on overflow.
size_t decodedBytes(long long width, long long height, size_t bytesPerPixel);

// Throws ImageError "PATH: cannot read WHAT: the header claims WxH pixels ..." when a
// dimension is not positive, when the pixels (`bytesPerPixel` each in memory) would not fit
// in availableMemory(), or when a large claim is out of proportion to the file's size
// (`channels` values per pixel in the file, kMaxValuesPerFileByte).
void checkDecodedSize(const std::string& path, const std::string& what, long long width,
                      long long height, int channels, size_t bytesPerPixel);

}  // namespace frep

// Multi-layer EXR through OpenEXR: the Frame's layers as float channels (one part, scanlines,
// ZIP). Channel names follow EXR conventions: R G B A, Z for depth, layer.channel otherwise.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

#include <cmath>
#include <exception>

#include "image/atomic_file.h"
#include "image/decode_budget.h"
#include "image/image_io.h"

namespace frep {
namespace {

// One channel: the layer vector, its components per pixel, and which component.
struct ChannelRef {
  const char* name;
  std::vector<float> Frame::*layer;
  int stride;
  int offset;
};

constexpr ChannelRef kChannels[] = {
    {"R", &Frame::color, 4, 0},         {"G", &Frame::color, 4, 1},
    {"B", &Frame::color, 4, 2},         {"A", &Frame::color, 4, 3},
    {"Z", &Frame::depth, 1, 0},         {"normal.X", &Frame::normal, 3, 0},
    {"normal.Y", &Frame::normal, 3, 1}, {"normal.Z", &Frame::normal, 3, 2},
    {"hit.Y", &Frame::hit, 1, 0},       {"steps.Y", &Frame::steps, 1, 0},
};

Imf::Slice sliceFor(std::vector<float>& v, int stride, int offset, int width, double fill,
                    int originX = 0, int originY = 0) {
  size_t xs = sizeof(float) * stride, ys = xs * width;
  char* base = reinterpret_cast<char*>(v.data() + offset) - originX * xs - originY * ys;
  return Imf::Slice(Imf::FLOAT, base, xs, ys, 1, 1, fill);
}

// The floats per pixel of a Frame's layers: colour 4, depth, normal 3, hit, steps.
constexpr size_t kFrameFloats = 10;

// Slices of f's layers for the channels the file has, f's row 0 at file row originY.
Imf::FrameBuffer frameBufferFor(Frame& f, const Imf::ChannelList& have, int originX, int originY) {
  Imf::FrameBuffer fb;
  for (const ChannelRef& c : kChannels)
    if (have.findChannel(c.name))
      fb.insert(c.name, sliceFor(f.*c.layer, c.stride, c.offset, f.width, 0.0, originX, originY));
  return fb;
}

void checkLayers(const Frame& f) {
  size_t n = f.pixels();
  if (f.width <= 0 || f.height <= 0 || f.color.size() != 4 * n || f.depth.size() != n ||
      f.normal.size() != 3 * n || f.hit.size() != n || f.steps.size() != n)
    throw ImageError("frame layers do not match its size");
}

}  // namespace

void writeExr(const Frame& frame, const std::string& path) {
  checkLayers(frame);
  AtomicFile out(path);
  try {
    Imf::Header header(frame.width, frame.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    Imf::FrameBuffer fb;
    Frame& f = const_cast<Frame&>(frame);  // OpenEXR's Slice wants a char*; writing only reads
    for (const ChannelRef& c : kChannels) {
      header.channels().insert(c.name, Imf::Channel(Imf::FLOAT));
      fb.insert(c.name, sliceFor(f.*c.layer, c.stride, c.offset, frame.width, 0.0));
    }
    Imf::OutputFile file(out.tempPath().c_str(), header);
    file.setFrameBuffer(fb);
    file.writePixels(frame.height);
  } catch (const std::exception& e) {
    throw ImageError(path + ": cannot write EXR: " + e.what());
  }
  out.commit();
}

Frame readExr(const std::string& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    const long long width = 1LL + dw.max.x - dw.min.x, height = 1LL + dw.max.y - dw.min.y;
    const Imf::ChannelList& have = file.header().channels();
    int channels = 0;
    for (auto c = have.begin(); c != have.end(); ++c) ++channels;
    checkDecodedSize(path, "EXR", width, height, channels, kFrameFloats * sizeof(float));
    for (const char* need : {"R", "G", "B"})
      if (!have.findChannel(need)) throw ImageError(path + ": EXR has no channel " + need);
    if (decodedBytes(width, height, kFrameFloats * sizeof(float)) > kProbeAboveBytes) {
      Frame lastRow;
      lastRow.resize(static_cast<int>(width), 1);
      file.setFrameBuffer(frameBufferFor(lastRow, have, dw.min.x, dw.max.y));
      file.readPixels(dw.max.y, dw.max.y);
    }
    Frame f;
    f.resize(static_cast<int>(width), static_cast<int>(height));
    std::fill(f.depth.begin(), f.depth.end(), INFINITY);
    if (!have.findChannel("A"))
      for (size_t i = 0; i < f.pixels(); ++i) f.color[4 * i + 3] = 1.0f;
    file.setFrameBuffer(frameBufferFor(f, have, dw.min.x, dw.min.y));
    file.readPixels(dw.min.y, dw.max.y);
    return f;
  } catch (const ImageError&) {
    throw;
  } catch (const std::exception& e) {
    throw ImageError(path + ": cannot read EXR: " + e.what());
  }
}

}  // namespace frep

// The number of pixels of a frame whose hit layer says the ray met the model: the count the
// stability tests compare between methods, backends and the reference.
#pragma once

#include "render/frame.h"

namespace frep::test {

inline long hitPixels(const Frame& f) {
  long n = 0;
  for (size_t i = 0; i < f.pixels(); ++i) n += f.hit[i] != 0.0f;
  return n;
}

}  // namespace frep::test

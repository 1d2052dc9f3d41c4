// Per-thread scratch storage for the evaluators: const eval() calls reuse one buffer per
// thread and element type, so evaluation allocates nothing once the buffer has grown.
#pragma once

#include <cstddef>
#include <vector>

namespace hfc {

template <class T, int Tag>
T* threadScratch(size_t n) {
  thread_local std::vector<T> buf;
  if (buf.size() < n) buf.resize(n);
  return buf.data();
}

}  // namespace hfc

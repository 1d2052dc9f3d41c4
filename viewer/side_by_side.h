// The compare view's side-by-side picture: two frames of one size next to each other, every
// layer (colour, depth, normal, hit, steps), so that its screenshot is two renders in one file.
#pragma once

#include <cstddef>

#include "render/frame.h"

namespace frep::viewer {

// a on the left, b on the right; both must have a's size.
Frame sideBySide(const Frame& a, const Frame& b);

}  // namespace frep::viewer

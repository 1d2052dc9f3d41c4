// Reading a cube-map environment (render/environment.h's EnvironmentMap) from image files.
#pragma once

#include <string>

#include "render/environment.h"

namespace frep {

// Loads the six faces px, nx, py, ny, pz, nz (.png or .exr, square, equal sizes) from a
// folder, or from one image file holding them all: a 6:1 strip in that order, or the 4:3
// horizontal cross (nx pz px nz across the middle, py above pz, ny below). Throws
// std::runtime_error naming the file on failure.
EnvironmentMap loadEnvironmentMap(const std::string& path);

}  // namespace frep

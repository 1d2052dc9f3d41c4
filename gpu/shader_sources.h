// The pass sources embedded at build time (gpu/shaders/*.glsl, see cmake/embed_files.cmake),
// with `#include "x.glsl"` lines expanded from the same set.
#pragma once

#include <string>
#include <string_view>

namespace frep::gpu {

// The raw embedded file; empty when unknown.
std::string_view embeddedShader(std::string_view name);

// The file with its includes expanded (each file at most once); throws RenderError for an
// unknown name.
std::string shaderSource(const std::string& name);

}  // namespace frep::gpu

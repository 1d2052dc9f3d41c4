// The pass sources embedded at build time (gpu/shaders/*.glsl, see cmake/embed_files.cmake),
// with `#include "x.glsl"` lines expanded from the same set.
#pragma once

#include <map>
#include <string>
#include <string_view>

namespace frep::gpu {

// The raw embedded file; empty when unknown.
std::string_view embeddedShader(std::string_view name);

// `#include "a"` reads file b where aliases maps a -> b (how a pass picks its root method).
using IncludeAliases = std::map<std::string, std::string>;

// The file with its includes expanded (each file at most once); throws RenderError for an
// unknown name.
std::string shaderSource(const std::string& name, const IncludeAliases& aliases = {});

}  // namespace frep::gpu

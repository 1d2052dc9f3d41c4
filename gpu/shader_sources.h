// The pass sources embedded at build time (gpu/shaders/*.glsl, see cmake/embed_files.cmake),
// with `#include "x.glsl"` lines expanded from the same set, and the constants they share with
// the C++ renderers (render/constants.h) as #define lines.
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

// "#define HF_NAME value" lines for render/constants.h (HF_MAX_LIGHTS, HF_CENTRAL_H,
// HF_NEWTON_*, HF_ENV_*), floats printed so that GLSL reads back the same float; every
// fragment pass gets them after its #version line.
std::string constantsPrelude();

}  // namespace frep::gpu

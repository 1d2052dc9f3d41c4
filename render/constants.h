// The numbers both backends use, written once. The C++ renderers include this header; the
// GPU passes get the same values as #define lines (HF_*) put before every pass's source
// (gpu/shader_sources.h: constantsPrelude), printed with enough digits to read back exactly.
#pragma once

#include <algorithm>

#include "render/vec.h"

namespace frep {

// Lights the GPU passes take (HF_MAX_LIGHTS, the size of the light uniform arrays).
inline constexpr int kMaxLights = 8;

// Central-difference normals (`normals = central`): the step per axis, in world units
// (HF_CENTRAL_H). The reference mode takes the same step in double.
inline constexpr double kCentralStepDouble = 1e-3;
inline constexpr float kCentralStep = static_cast<float>(kCentralStepDouble);
static_assert(kCentralStep == 1e-3f);

// Safeguarded Newton on a sign-search bracket (docs/ray_methods.md): at most this many
// iterations (HF_NEWTON_MAX_ITERATIONS), and a step shorter than this fraction of the
// tolerance has converged (HF_NEWTON_CONVERGED).
inline constexpr int kNewtonMaxIterations = 50;
inline constexpr float kNewtonConverged = 1.0f / 16.0f;

// The procedural environment (no cube map given): below the horizon d.y < kEnvHorizon a
// checkered ground (squares of 1 / kEnvCheckerScale at unit distance below the eye) fading
// into haze towards the horizon (fully visible at d.y = -1 / kEnvGroundFade); above it a sky
// gradient from kEnvSkyLow (horizon) to kEnvSkyHigh (zenith). HF_ENV_* in GLSL.
inline constexpr float kEnvHorizon = -0.02f;
inline constexpr float kEnvCheckerScale = 0.5f;
inline constexpr float kEnvGroundFade = 4.0f;
inline constexpr Vec3 kEnvTileLight{0.85f, 0.85f, 0.8f};
inline constexpr Vec3 kEnvTileDark{0.2f, 0.25f, 0.3f};
inline constexpr Vec3 kEnvHaze{0.6f, 0.65f, 0.7f};
inline constexpr Vec3 kEnvSkyLow{0.7f, 0.75f, 0.8f};
inline constexpr Vec3 kEnvSkyHigh{0.25f, 0.45f, 0.85f};

// The offset of every secondary ray's origin from its surface point (docs/secondary_rays.md:
// eps = max(10 tol, 1e-3)); the GPU passes take it as the uniform u_eps.
inline float secondaryRayOffset(float tolerance) { return std::max(10.0f * tolerance, 1e-3f); }

}  // namespace frep

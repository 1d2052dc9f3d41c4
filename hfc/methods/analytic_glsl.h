// The model-specific GLSL of the analytic method: the leaf count and degrees, the uniform
// holding the leaf coefficients, and the CSG combination hf_csg. The generic solver and ray
// loop are in gpu/shaders/root_analytic.glsl.
#pragma once

#include <string>
#include <vector>

#include "hfc/methods/analytic.h"

namespace hfc {

// Defines: #define HF_LEAVES n; const int hf_leaf_degree[n]; uniform float hf_poly[35 n + 3];
// HF_CENTRE (the model's centre, from hf_poly); float hf_csg(float v[HF_LEAVES]).
std::string emitAnalyticGlsl(const AnalyticModel& m);

// The values of hf_poly: 35 per leaf (rayLeaf: expanded about the centre, graded monomial
// order), then the centre's 3; recompute when a[] changes.
std::vector<float> analyticUniforms(const AnalyticModel& m);

}  // namespace hfc

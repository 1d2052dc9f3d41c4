// Which root search a frame uses on the GPU (approx, interval, analytic; auto picks analytic
// when the model is a CSG of polynomials of degree <= 4, else approx) and the GLSL each needs.
#pragma once

#include <string>
#include <vector>

#include "gpu/passes/pass_chain.h"
#include "hfc/glsl/glsl_emitter.h"
#include "hfc/ir/ir.h"
#include "render/scene.h"

namespace frep::gpu {

struct MethodChoice {
  Method method = Method::Approx;  // never Auto
  std::string reason;
  std::string analyticCode;         // hfc::emitAnalyticGlsl (analytic only)
  std::vector<float> analyticPoly;  // the hf_poly uniform (analytic only)
};

// program may be null (a renderer made from GLSL): then only approx, and interval when the
// GLSL defines hf_interval. Throws RenderError when the requested method cannot apply.
MethodChoice chooseMethod(const Scene& scene, const hfc::Program* program,
                          const hfc::GlslModel& glsl);

// The model code for a method: the value and gradient forms always, the interval form for
// interval only (it is large and slows compiles), the analytic part appended for analytic;
// the double value form (hf_value_d) when emitDouble (docs/ray_methods.md, "Float overflow").
hfc::GlslModel emitForMethod(const hfc::Program& program, Method method,
                             const std::string& analyticCode, bool emitDouble = false);

// Whether the frame's model can leave float's range over the scene box
// (hfc::mayLeaveFloatRange), so that its chain needs the double value form.
bool needsDoubleValue(const Scene& scene, const hfc::Program& program);

// Uploads hf_poly to every pass of the chain that has it (coefficients depend on a[]).
void setAnalyticUniforms(PassChain& chain, const std::vector<float>& poly);

}  // namespace frep::gpu

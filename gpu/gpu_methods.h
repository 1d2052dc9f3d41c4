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

// The optional parts of a chain's model code, decided per scene.
struct ModelForms {
  bool doubleValue = false;  // hf_value_d (docs/ray_methods.md, "Float overflow")
  bool spanCull = false;     // approx: hf_interval and HF_SPAN_CULL ("Span culling")
  bool operator==(const ModelForms&) const = default;
};

// The model code for a method: the value and gradient forms always, the interval form for
// interval (it is large and slows compiles) and for approx with forms.spanCull, the analytic
// part appended for analytic; the double value form when forms.doubleValue.
hfc::GlslModel emitForMethod(const hfc::Program& program, Method method,
                             const std::string& analyticCode, ModelForms forms = {});

// The forms the frame's chain needs: the double value form where the model can leave float's
// range over the scene box (hfc::mayLeaveFloatRange); span culling where a ray of the approx
// search can take thousands of samples (hfc::spanCullPays) and the model has an interval form.
ModelForms formsFor(const Scene& scene, const hfc::Program& program, Method method);

// Uploads hf_poly to every pass of the chain that has it (coefficients depend on a[]).
void setAnalyticUniforms(PassChain& chain, const std::vector<float>& poly);

}  // namespace frep::gpu

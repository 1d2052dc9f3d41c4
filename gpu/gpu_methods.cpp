// Method choice and per-method GLSL for the GPU renderer.
#include "gpu/gpu_methods.h"

#include <algorithm>
#include <cstdio>

#include "hfc/methods/analytic.h"
#include "hfc/methods/analytic_glsl.h"
#include "hfc/methods/float_range.h"
#include "hfc/methods/method_choice.h"
#include "hfc/methods/sign_grid.h"
#include "hfc/methods/span_cull.h"
#include "render/renderer.h"

namespace frep::gpu {

MethodChoice chooseMethod(const Scene& scene, const hfc::Program* program,
                          const hfc::GlslModel& glsl) {
  MethodChoice c;
  if (!program) {  // a renderer made from GLSL: no IR to recognise
    switch (scene.method.method) {
      case Method::Analytic: throw RenderError("the analytic method needs the compiled model");
      case Method::Interval:
        if (glsl.code.find("hf_interval(") == std::string::npos)
          throw RenderError("the interval method needs the model's interval form (hf_interval)");
        c.method = Method::Interval;
        c.reason = "requested";
        return c;
      case Method::Auto:
        c.reason = "auto: approximate (no compiled model for the analytic test)";
        return c;
      case Method::Approx: c.reason = "requested"; return c;
    }
  }
  // the rule is hfc's (hfc/methods/method_choice.h), shared with the CPU renderer
  std::vector<double> params(std::max<size_t>(program->aDim, scene.params.size()), 0.0);
  for (size_t i = 0; i < scene.params.size(); ++i) params[i] = scene.params[i];
  hfc::MethodChoice h = hfc::chooseMethod(*program, params, scene.method.method);
  if (!h.ok)
    throw RenderError("the analytic method does not apply to this model: " + h.reason +
                      " (use --method approx or interval)");
  c.reason = h.reason;
  if (h.method == Method::Interval) c.method = Method::Interval;
  if (h.method == Method::Analytic) {
    hfc::AnalyticRecognition r = hfc::recogniseAnalytic(*program, params);
    if (!r.model)
      throw RenderError("the analytic method does not apply to this model: " + r.reason);
    c.method = Method::Analytic;
    c.analyticCode = hfc::emitAnalyticGlsl(*r.model);
    c.analyticPoly = hfc::analyticUniforms(*r.model);
  }
  return c;
}

// Appends lines to the model code, keeping its line map whole.
static void appendLines(hfc::GlslModel& m, const std::string& text) {
  if (!m.code.empty() && m.code.back() != '\n') m.code += '\n';
  m.code += text;
  if (!m.code.empty() && m.code.back() != '\n') m.code += '\n';
  int lines = 0;
  for (char ch : m.code) lines += ch == '\n';
  m.lineMap.resize(lines, 0);
}

hfc::GlslModel emitForMethod(const hfc::Program& program, Method method,
                             const std::string& analyticCode, ModelForms forms) {
  const bool cull = forms.spanCull && method == Method::Approx;
  hfc::GlslOptions go;
  go.emitInterval = method == Method::Interval || cull;
  go.emitDouble = forms.doubleValue;  // every method: the normal of a hit with no float gradient
  hfc::GlslModel m = hfc::emitGlsl(program, go);
  m.file = program.file;
  if (method == Method::Analytic) {
    // Only the passes that include root_analytic.glsl (HF_METHOD_ANALYTIC) get the part: it
    // calls solvePoly, which the shade pass does not have (a link error for coloured models).
    appendLines(m, "#if defined(HF_METHOD_ANALYTIC)\n" + analyticCode);
    appendLines(m, "#endif");
  }
  if (cull && m.code.find("hf_interval(") != std::string::npos) {
    char constants[256];
    std::snprintf(constants, sizeof constants,
                  "#define HF_SPAN_CULL 1\n#define HF_SPAN_CULL_FIRST %d\n"
                  "#define HF_SPAN_CULL_LONGEST %d\n#define HF_SPAN_CULL_PAD %.9e\n"
                  "#define HF_SPAN_CULL_MARGIN %.9e",
                  hfc::kSpanCullFirstRun, hfc::kSpanCullLongestRun, hfc::kSpanCullPad,
                  hfc::kSignMargin);
    appendLines(m, constants);
  }
  return m;
}

ModelForms formsFor(const Scene& scene, const hfc::Program& program, Method method) {
  const float lo[3] = {scene.boxMin.x, scene.boxMin.y, scene.boxMin.z};
  const float hi[3] = {scene.boxMax.x, scene.boxMax.y, scene.boxMax.z};
  ModelForms f;
  f.doubleValue = hfc::mayLeaveFloatRange(program, lo, hi, scene.params);
  f.spanCull = method == Method::Approx &&
               hfc::spanCullPays(program, lo, hi, scene.method.step, scene.method.maxSteps);
  return f;
}

void setAnalyticUniforms(PassChain& chain, const std::vector<float>& poly) {
  // every pass that searches roots: first_hit and the secondary-ray passes
  for (size_t i = 0; i < chain.size(); ++i) {
    const ShaderProgram& p = chain.pass(i).program();
    GLint loc = p.location("hf_poly");
    if (loc < 0) loc = p.location("hf_poly[0]");
    if (loc >= 0 && !poly.empty())
      glProgramUniform1fv(p.id(), loc, static_cast<GLsizei>(poly.size()), poly.data());
  }
}

}  // namespace frep::gpu

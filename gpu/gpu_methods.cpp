// Method choice and per-method GLSL for the GPU renderer.
#include "gpu/gpu_methods.h"

#include "frep/scene/renderer.h"
#include "hfc/methods/analytic.h"
#include "hfc/methods/analytic_glsl.h"

namespace frep::gpu {

namespace {

hfc::AnalyticRecognition recognise(const hfc::Program& p, const Scene& s) {
  std::vector<double> params(std::max<size_t>(p.aDim, s.params.size()), 0.0);
  for (size_t i = 0; i < s.params.size(); ++i) params[i] = s.params[i];
  return hfc::recogniseAnalytic(p, params);
}

void fillAnalytic(MethodChoice& c, const hfc::AnalyticModel& m) {
  c.method = RootMethod::Analytic;
  c.analyticCode = hfc::emitAnalyticGlsl(m);
  c.analyticPoly = hfc::analyticUniforms(m);
}

}  // namespace

const char* methodName(RootMethod m) {
  switch (m) {
    case RootMethod::Approx: return "approx";
    case RootMethod::Interval: return "interval";
    case RootMethod::Analytic: return "analytic";
  }
  return "approx";
}

MethodChoice chooseMethod(const Scene& scene, const hfc::Program* program,
                          const hfc::GlslModel& glsl) {
  MethodChoice c;
  switch (scene.method.method) {
    case Method::Approx:
      c.reason = "requested";
      return c;
    case Method::Interval:
      if (!program && glsl.code.find("hf_interval(") == std::string::npos)
        throw RenderError("the interval method needs the model's interval form (hf_interval)");
      c.method = RootMethod::Interval;
      c.reason = "requested";
      return c;
    case Method::Analytic: {
      if (!program) throw RenderError("the analytic method needs the compiled model");
      hfc::AnalyticRecognition r = recognise(*program, scene);
      if (!r.model)
        throw RenderError("the analytic method does not apply to this model: " + r.reason +
                          " (use --method approx or interval)");
      fillAnalytic(c, *r.model);
      c.reason = "requested";
      return c;
    }
    case Method::Auto: {
      if (!program) {
        c.reason = "auto: approximate (no compiled model for the analytic test)";
        return c;
      }
      hfc::AnalyticRecognition r = recognise(*program, scene);
      if (r.model) {
        fillAnalytic(c, *r.model);
        c.reason = "auto: a CSG of polynomials of degree <= 4";
      } else {
        c.reason = "auto: approximate, not analytic: " + r.reason;
      }
      return c;
    }
  }
  return c;
}

hfc::GlslModel emitForMethod(const hfc::Program& program, RootMethod method,
                             const std::string& analyticCode) {
  hfc::GlslOptions go;
  go.emitInterval = method == RootMethod::Interval;
  hfc::GlslModel m = hfc::emitGlsl(program, go);
  m.file = program.file;
  if (method == RootMethod::Analytic) {
    if (!m.code.empty() && m.code.back() != '\n') m.code += '\n';
    // Only the passes that include root_analytic.glsl (HF_METHOD_ANALYTIC) get the part: it
    // calls solvePoly, which the shade pass does not have (a link error for coloured models).
    m.code += "#if defined(HF_METHOD_ANALYTIC)\n";
    m.code += analyticCode;
    if (!m.code.empty() && m.code.back() != '\n') m.code += '\n';
    m.code += "#endif\n";
    int lines = 0;
    for (char ch : m.code) lines += ch == '\n';
    m.lineMap.resize(lines, 0);
  }
  return m;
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

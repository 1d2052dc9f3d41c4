// libFuzzer, differential: the analytic method against the sign search, on random CSG of
// quadrics. The input's bytes choose a HyperFun model (spheres, ellipsoids, cylinders,
// planes and hyperboloids joined by | & \ ~ min max), which is compiled from text, recognised
// as analytic, and cut by a few rays. Along each ray, in double:
//  * a sign-search sample clearly inside (f > tau) must not come before the analytic hit;
//  * just past an analytic hit the model must reach inside (f > -tau): a hit is an entry.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"
#include "hfc/methods/analytic.h"

namespace {

// Reads decisions from the fuzz input; past its end, zeros.
class ByteReader {
 public:
  ByteReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  int pick(int n) { return next() % n; }
  double in(double lo, double hi) { return lo + (hi - lo) * next() / 255.0; }
  bool done() const { return at_ >= size_; }

 private:
  uint8_t next() { return at_ < size_ ? data_[at_++] : 0; }
  const uint8_t* data_;
  size_t size_, at_ = 0;
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "(%.6g)", v);
  return b;
}

std::string offset(int axis, double c) {
  return "(x[" + std::to_string(axis) + "]-" + num(c) + ")";
}

std::string quadric(ByteReader& in) {
  double cx = in.in(-1, 1), cy = in.in(-1, 1), cz = in.in(-1, 1);
  std::string dx = offset(1, cx), dy = offset(2, cy), dz = offset(3, cz);
  switch (in.pick(5)) {
    case 0: return num(in.in(0.01, 2)) + "-" + dx + "^2-" + dy + "^2-" + dz + "^2";
    case 1:
      return "1-(" + dx + "/" + num(in.in(0.1, 1.5)) + ")^2-(" + dy + "/" + num(in.in(0.1, 1.5)) +
             ")^2-(" + dz + "/" + num(in.in(0.1, 1.5)) + ")^2";
    case 2: {
      std::string d[3] = {dx, dy, dz};
      int axis = in.pick(3);
      return num(in.in(0.01, 1)) + "-" + d[(axis + 1) % 3] + "^2-" + d[(axis + 2) % 3] + "^2";
    }
    case 3:
      return num(in.in(-1, 1)) + "*x[1]+" + num(in.in(-1, 1)) + "*x[2]+" + num(in.in(-1, 1)) +
             "*x[3]-" + num(in.in(-1, 1));
    default: return num(in.in(-0.5, 0.5)) + "-" + dx + "^2-" + dy + "^2+" + dz + "^2";
  }
}

std::string csg(ByteReader& in, int depth) {
  if (depth == 0 || in.done() || in.pick(3) == 0) return "(" + quadric(in) + ")";
  std::string a = csg(in, depth - 1);
  switch (in.pick(6)) {
    case 0: return "(" + a + "|" + csg(in, depth - 1) + ")";
    case 1: return "(" + a + "&" + csg(in, depth - 1) + ")";
    case 2: return "(" + a + "\\" + csg(in, depth - 1) + ")";
    case 3: return "max(" + a + "," + csg(in, depth - 1) + ")";
    case 4: return "min(" + a + "," + csg(in, depth - 1) + ")";
    default: return "(~" + a + ")";
  }
}

double valueAt(const hfc::PointEvaluator& pe, const double o[3], const double d[3], double t) {
  double x[3] = {o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]};
  static const double noParams[1] = {0.0};  // a[1], which the models never read
  hfc::PointResult r = pe.eval(x, noParams);
  return r.status == hfc::EvalStatus::Ok ? r.value : -1.0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ByteReader in(data, size);
  std::string text = "model(x[3], a[1]) {\n  model = " + csg(in, 4) + ";\n}\n";
  hfc::CompiledModel m = hfc::compileSource(text, "fuzz.hf", hfc::CompileOptions{});
  if (!m.ok) __builtin_trap();  // the generator writes only valid models
  const double params[1] = {0.0};
  hfc::AnalyticRecognition rec = hfc::recogniseAnalytic(m.program, params);
  if (!rec.model) __builtin_trap();  // CSG of quadrics is always analytic
  hfc::PointEvaluator pe(m.program);
  const double tau = 1e-6, step = 1e-2, t1 = 12;
  for (int ray = 0; ray < 4; ++ray) {
    double o[3] = {in.in(-6, 6), in.in(-6, 6), 6}, d[3];
    double len = 0;
    for (int k = 0; k < 3; ++k) {
      d[k] = in.in(-1, 1) - o[k];
      len += d[k] * d[k];
    }
    len = std::sqrt(len);
    for (double& c : d) c /= len;
    hfc::AnalyticHit hit = hfc::analyticIntersect<double>(*rec.model, o, d, 0.0, t1);
    double until = hit.hit ? hit.t - 1e-6 : t1;
    for (double t = 0; t < until; t += step)
      if (valueAt(pe, o, d, t) > tau) __builtin_trap();  // inside before the analytic hit
    if (!hit.hit) continue;
    bool entered = false;
    for (double e : {1e-7, 1e-6, 1e-5, 1e-4, 1e-3})
      entered = entered || valueAt(pe, o, d, hit.t + e) > -tau;
    if (!entered) __builtin_trap();  // a hit where the model never reaches inside
  }
  return 0;
}

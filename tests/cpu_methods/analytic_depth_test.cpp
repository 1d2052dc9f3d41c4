// Analytic depths against closed forms: sphere, ellipsoid, torus and cup, CPU
// double (reference mode, 1e-6 relative) and float (fast mode, 1e-4 relative).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "frep/scene/camera.h"
#include "tests/cpu_methods/render_helpers.h"

namespace frep::cpu::test {
namespace {

// The first entry of o + t d into a solid given by its exact implicit function g (inside
// g >= 0), in double: the quadric's closed form where one exists (quadric != nullptr),
// else a fine scan and 80 bisections of g.
using Closed = std::function<bool(const double* o, const double* d, double t0, double t1, double& t)>;

bool scanRoot(const std::function<double(const double*)>& g, const double* o, const double* d,
              double t0, double t1, double& t) {
  auto at = [&](double s) {
    const double p[3] = {o[0] + s * d[0], o[1] + s * d[1], o[2] + s * d[2]};
    return g(p);
  };
  if (at(t0) >= 0) return t = t0, true;
  double a = t0;
  for (double b = t0 + 1e-3;; b = std::min(b + 1e-3, t1)) {
    if (at(b) >= 0) {
      for (int k = 0; k < 80; ++k) {
        const double m = 0.5 * (a + b);
        (at(m) >= 0 ? b : a) = m;
      }
      t = 0.5 * (a + b);
      return true;
    }
    if (b >= t1) return false;
    a = b;
  }
}

// Entry into the quadric (p-c)^T diag(w) (p-c) <= 1 (the near root).
bool ellipsoidEntry(const double* c, const double* w, const double* o, const double* d, double& t) {
  double A = 0, B = 0, C = -1;
  for (int k = 0; k < 3; ++k) {
    const double q = o[k] - c[k];
    A += w[k] * d[k] * d[k], B += w[k] * q * d[k], C += w[k] * q * q;
  }
  const double disc = B * B - A * C;
  if (disc < 0) return false;
  const double s = -B - std::copysign(std::sqrt(disc), B);  // no cancellation
  double r1 = C / s, r2 = s / A;
  if (r1 > r2) std::swap(r1, r2);
  t = r1;
  return true;
}

struct Checked {
  int compared = 0, mismatched = 0;
  double worst = 0;
};

// Renders s with --method analytic and compares each hit depth with closed(...).
Checked compare(const std::string& model, Scene s, bool reference, const Closed& closed) {
  hfc::Program p;
  std::string err;
  EXPECT_TRUE(compileAsset(model, p, &err)) << err;
  s.method.method = Method::Analytic;
  RenderInfo info;
  Frame f = renderWith(p, s, reference, &info);
  EXPECT_EQ(info.methodUsed, "analytic");
  CameraFrame cam = cameraFrame(s);
  Checked c;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const size_t i = static_cast<size_t>(y) * s.width + x;
      Vec3 d = primaryDirection(cam, x, y, s.width, s.height);
      const double od[3] = {cam.eye[0], cam.eye[1], cam.eye[2]}, dd[3] = {d[0], d[1], d[2]};
      float t0, t1;
      double t = 0;
      const bool inBox = clipToBox(cam.eye, d, s.boxMin, s.boxMax, t0, t1);
      const bool want = inBox && closed(od, dd, t0, t1, t) && t <= t1;
      if (want != (f.hit[i] != 0.0f)) {
        ++c.mismatched;
        continue;
      }
      if (!want) continue;
      ++c.compared;
      c.worst = std::max(c.worst, std::fabs(f.depth[i] - t) / t);
    }
  return c;
}

Scene sceneFor(const std::string& model, int size) {
  Scene s = loadSceneFile(findSceneFor(assetPath(model)));
  s.width = s.height = size;
  return s;
}

TEST(AnalyticDepth, SphereMatchesClosedForm) {
  const double c[3] = {0, 0, 0}, w[3] = {1.0 / 16, 1.0 / 16, 1.0 / 16};
  Closed closed = [&](const double* o, const double* d, double, double, double& t) {
    return ellipsoidEntry(c, w, o, d, t);
  };
  for (bool ref : {true, false}) {
    Checked r = compare("models/sphere.hf", sceneFor("models/sphere.hf", 32), ref, closed);
    EXPECT_GT(r.compared, 200);
    EXPECT_EQ(r.mismatched, 0);
    EXPECT_LT(r.worst, ref ? 1e-6 : 1e-4) << (ref ? "double" : "float");
  }
}

TEST(AnalyticDepth, EllipsoidMatchesClosedForm) {
  const double c[3] = {1, 0.5, -0.5}, w[3] = {1.0 / 36, 1.0 / 9, 1.0 / 16};
  Closed closed = [&](const double* o, const double* d, double, double, double& t) {
    return ellipsoidEntry(c, w, o, d, t);
  };
  for (bool ref : {true, false}) {
    Checked r = compare("models/ellipsoid.hf", sceneFor("models/ellipsoid.hf", 32), ref, closed);
    EXPECT_GT(r.compared, 200);
    EXPECT_EQ(r.mismatched, 0);
    EXPECT_LT(r.worst, ref ? 1e-6 : 1e-4) << (ref ? "double" : "float");
  }
}

TEST(AnalyticDepth, TorusMatchesExactRoot) {
  // hfTorusY(x, 0, R = 5, r = 1.5): (sqrt(x^2 + z^2) - 5)^2 + y^2 <= 1.5^2.
  auto g = [](const double* p) {
    const double q = std::sqrt(p[0] * p[0] + p[2] * p[2]) - 5;
    return 2.25 - q * q - p[1] * p[1];
  };
  Closed closed = [&](const double* o, const double* d, double t0, double t1, double& t) {
    return scanRoot(g, o, d, t0, t1, t);
  };
  for (bool ref : {true, false}) {
    Checked r = compare("models/torus.hf", sceneFor("models/torus.hf", 32), ref, closed);
    EXPECT_GT(r.compared, 200);
    EXPECT_LE(r.mismatched, 2);  // grazing rays the 1e-3 scan may miss
    EXPECT_LT(r.worst, ref ? 1e-6 : 1e-4) << (ref ? "double" : "float");
  }
}

TEST(AnalyticDepth, CupAxisRaysHitTheInnerBowl) {
  // Looking straight down the cup's axis (narrow field of view): every ray passes the empty
  // inside of the bowl and enters the shell at the far root of the inner sphere
  // |p - (0, 3.5, 0)| = 5.56 (near y = -2.06, inside the leg's cone, no leg there).
  Scene s = sceneFor("models/cup.hf", 24);
  s.camera.autoFrame = false;
  s.camera.eye = {0, 20, 0};
  s.camera.target = {0, -1, 0};
  s.camera.up = {0, 0, -1};
  s.camera.fovDeg = 6;
  Closed closed = [](const double* o, const double* d, double, double, double& t) {
    const double q[3] = {o[0], o[1] - 3.5, o[2]};
    const double b = q[0] * d[0] + q[1] * d[1] + q[2] * d[2];
    const double c = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] - 5.56 * 5.56;
    const double disc = b * b - c;
    if (disc < 0) return false;
    const double s = -b - std::copysign(std::sqrt(disc), b);
    t = std::max(c / s, s);  // the far root (leaving the inner sphere)
    return true;
  };
  for (bool ref : {true, false}) {
    Checked r = compare("models/cup.hf", s, ref, closed);
    EXPECT_EQ(r.compared, 24 * 24);
    EXPECT_EQ(r.mismatched, 0);
    EXPECT_LT(r.worst, ref ? 1e-6 : 1e-4) << (ref ? "double" : "float");
  }
}

TEST(AnalyticMethod, NonPolynomialModelIsRefusedWithItsReason) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileAsset("models/noise_csg.hf", p, &err)) << err;
  Scene s = sceneFor("models/noise_csg.hf", 8);
  s.method.method = Method::Analytic;
  try {
    renderWith(p, s, false);
    FAIL() << "analytic accepted a noise model";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("analytic"), std::string::npos) << e.what();
    EXPECT_GT(std::string(e.what()).size(), 30u) << e.what();
  }
  s.method.method = Method::Auto;
  RenderInfo info;
  renderWith(p, s, false, &info);
  EXPECT_EQ(info.methodUsed, "approx");
  EXPECT_FALSE(info.methodReason.empty());
}

}  // namespace
}  // namespace frep::cpu::test

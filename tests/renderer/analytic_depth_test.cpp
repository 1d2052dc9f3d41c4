// The analytic method's depths against exact answers in double, on the scenes' views and on
// grazing ones where float quartics go wrong: the sphere, the ellipsoid and the torus against
// their closed forms (every pixel's hit or miss right), the cup straight down its axis against
// the inner bowl sphere, the cup's own and grazing views and the torus skimmed along its top
// against hfc::analyticIntersect<double>; depth within 1e-4 relative everywhere. A model that
// is no polynomial CSG is refused with a reason.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "hfc/methods/analytic.h"
#include "render/camera.h"
#include "tests/renderer/assets.h"
#include "tests/renderer/backend.h"
#include "tests/renderer/closed_forms.h"

namespace frep::test {
namespace {

constexpr int kSize = 48;
constexpr double kMaxRel = 1e-4;  // float: relative depth error
// Hit/miss disagreements with the double routine allowed on CSG views: 0.5% of the pixels.
constexpr int kMaxMismatched = kSize * kSize / 200;

class AnalyticDepth : public BackendTest {
 protected:
  struct Checked {
    int compared = 0, mismatched = 0, over = 0;
    double worst = 0;
  };

  // Renders the model with --method analytic and compares every pixel with exact(...).
  Checked check(const std::string& model, const Scene& scene, const ClosedForm& exact) {
    hfc::Program p;
    std::string err;
    EXPECT_TRUE(compileAsset(model, p, &err)) << err;
    Scene s = scene;
    s.method.method = Method::Analytic;
    RenderInfo info;
    const Frame f = render(p, s, &info, assetPath(model));
    EXPECT_EQ(info.methodUsed, "analytic") << info.methodReason;
    const CameraFrame cam = cameraFrame(s);
    Checked c;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        const size_t i = static_cast<size_t>(y) * s.width + x;
        const Vec3 d = primaryDirection(cam, x, y, s.width, s.height);
        const double od[3] = {cam.eye[0], cam.eye[1], cam.eye[2]}, dd[3] = {d[0], d[1], d[2]};
        float t0, t1;
        double t = 0;
        const bool inBox = clipToBox(cam.eye, d, s.boxMin, s.boxMax, t0, t1);
        const bool want = inBox && exact(od, dd, t0, t1, t) && t <= t1;
        if (want != (f.hit[i] == 1.0f)) {
          ++c.mismatched;
          continue;
        }
        if (!want) continue;
        ++c.compared;
        const double rel = std::fabs(f.depth[i] - t) / std::max(t, 1e-6);
        c.worst = std::max(c.worst, rel);
        c.over += rel > kMaxRel;
      }
    RecordProperty("worst_rel", std::to_string(c.worst));
    return c;
  }

  // The analytic method's double-precision routine on the model's recognised CSG.
  static ClosedForm analyticReference(const std::string& model) {
    hfc::Program p;
    std::string err;
    EXPECT_TRUE(compileAsset(model, p, &err)) << err;
    std::vector<double> params(std::max<size_t>(p.aDim, 1), 0.0);
    auto rec = hfc::recogniseAnalytic(p, params);
    EXPECT_TRUE(rec.model) << rec.reason;
    std::shared_ptr<const hfc::AnalyticModel> m;
    if (rec.model) m = std::make_shared<const hfc::AnalyticModel>(std::move(*rec.model));
    return [m](const double* o, const double* d, double t0, double t1, double& t) {
      if (!m) return false;
      const hfc::AnalyticHit h = hfc::analyticIntersect<double>(*m, o, d, t0, t1);
      t = h.t;
      return h.hit;
    };
  }

  // A view level with eye, looking at target (the scene's box and the rest of its settings).
  static Scene grazing(const std::string& model, Vec3 eye, Vec3 target) {
    Scene s = sceneFor(model, kSize);
    s.camera.autoFrame = false;
    s.camera.eye = eye;
    s.camera.target = target;
    return s;
  }
};

TEST_P(AnalyticDepth, SphereMatchesClosedForm) {
  const double c[3] = {0, 0, 0}, w[3] = {1.0 / 16, 1.0 / 16, 1.0 / 16};
  Checked r = check("models/sphere.hf", sceneFor("models/sphere.hf", kSize),
                    [&](const double* o, const double* d, double, double, double& t) {
                      return ellipsoidEntry(c, w, o, d, t);
                    });
  EXPECT_GT(r.compared, 200);
  EXPECT_EQ(r.mismatched, 0);
  EXPECT_EQ(r.over, 0) << "worst relative depth error " << r.worst;
}

TEST_P(AnalyticDepth, EllipsoidMatchesClosedForm) {
  const double c[3] = {1, 0.5, -0.5}, w[3] = {1.0 / 36, 1.0 / 9, 1.0 / 16};
  Checked r = check("models/ellipsoid.hf", sceneFor("models/ellipsoid.hf", kSize),
                    [&](const double* o, const double* d, double, double, double& t) {
                      return ellipsoidEntry(c, w, o, d, t);
                    });
  EXPECT_GT(r.compared, 200);
  EXPECT_EQ(r.mismatched, 0);
  EXPECT_EQ(r.over, 0) << "worst relative depth error " << r.worst;
}

// hfTorusY(x, 0, R = 5, r = 1.5): (sqrt(x^2 + z^2) - 5)^2 + y^2 <= 1.5^2.
ClosedForm torusRoot() {
  return [](const double* o, const double* d, double t0, double t1, double& t) {
    return scanRoot(
        [](const double* p) {
          const double q = std::sqrt(p[0] * p[0] + p[2] * p[2]) - 5;
          return 2.25 - q * q - p[1] * p[1];
        },
        o, d, t0, t1, t);
  };
}

TEST_P(AnalyticDepth, TorusMatchesExactRoot) {
  Checked r = check("models/torus.hf", sceneFor("models/torus.hf", kSize), torusRoot());
  EXPECT_GT(r.compared, 200);
  EXPECT_LE(r.mismatched, 2);  // grazing rays the 1e-3 scan may miss
  EXPECT_EQ(r.over, 0) << "worst relative depth error " << r.worst;
}

// Level with the top of the torus tube (y = 1.5): rays skim it.
TEST_P(AnalyticDepth, TorusGrazingMatchesTheDoubleRoutine) {
  Scene s = grazing("models/torus.hf", {0, 1.45f, 22}, {0, 1.45f, 0});
  Checked r = check("models/torus.hf", s, analyticReference("models/torus.hf"));
  EXPECT_GT(r.compared, 100);
  EXPECT_LE(r.mismatched, kMaxMismatched) << "silhouette rays within float rounding of tangent";
  EXPECT_EQ(r.over, 0) << "worst relative depth error " << r.worst;
}

TEST_P(AnalyticDepth, CupMatchesTheDoubleRoutine) {
  Checked r =
      check("models/cup.hf", sceneFor("models/cup.hf", kSize), analyticReference("models/cup.hf"));
  EXPECT_GT(r.compared, 100);
  EXPECT_LE(r.mismatched, kMaxMismatched) << "silhouette rays within float rounding of tangent";
  EXPECT_EQ(r.over, 0) << "worst relative depth error " << r.worst;
}

// Level with the cup's rim (bowl sphere centre y = 3.5): rays skim the rim and the bowl's top.
TEST_P(AnalyticDepth, CupGrazingMatchesTheDoubleRoutine) {
  Scene s = grazing("models/cup.hf", {0, 3.45f, 24}, {0, 3.4f, 0});
  Checked r = check("models/cup.hf", s, analyticReference("models/cup.hf"));
  EXPECT_GT(r.compared, 100);
  EXPECT_LE(r.mismatched, kMaxMismatched) << "silhouette rays within float rounding of tangent";
  EXPECT_EQ(r.over, 0) << "worst relative depth error " << r.worst;
}

// Straight down the cup's axis (narrow field of view): every ray passes the empty inside of the
// bowl and enters the shell at the far root of the inner sphere |p - (0, 3.5, 0)| = 5.56 (near
// y = -2.06, inside the leg's cone, no leg there).
TEST_P(AnalyticDepth, CupAxisRaysHitTheInnerBowl) {
  Scene s = sceneFor("models/cup.hf", kSize);
  s.camera.autoFrame = false;
  s.camera.eye = {0, 20, 0};
  s.camera.target = {0, -1, 0};
  s.camera.up = {0, 0, -1};
  s.camera.fovDeg = 6;
  const double c[3] = {0, 3.5, 0};
  Checked r =
      check("models/cup.hf", s, [&](const double* o, const double* d, double, double, double& t) {
        return sphereExit(c, 5.56, o, d, t);
      });
  EXPECT_EQ(r.compared, kSize * kSize);
  EXPECT_EQ(r.mismatched, 0);
  EXPECT_EQ(r.over, 0) << "worst relative depth error " << r.worst;
}

TEST_P(AnalyticDepth, NonPolynomialModelIsRefusedWithItsReason) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileAsset("models/noise_csg.hf", p, &err)) << err;
  Scene s = sceneFor("models/noise_csg.hf", 8);
  s.method.method = Method::Analytic;
  auto r = renderer(p, assetPath("models/noise_csg.hf"));
  RenderInfo info;
  try {
    r->render(s, info);
    FAIL() << "analytic accepted a noise model";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("analytic"), std::string::npos) << e.what();
    EXPECT_GT(std::string(e.what()).size(), 30u) << e.what();
  }
  s.method.method = Method::Auto;
  r->render(s, info);
  EXPECT_EQ(info.methodUsed, "approx");
  EXPECT_FALSE(info.methodReason.empty());
}

FREP_INSTANTIATE_FOR_BACKENDS(AnalyticDepth);

}  // namespace
}  // namespace frep::test

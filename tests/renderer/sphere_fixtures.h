// Hand-built spheres for the renderer tests, written with hfc::Builder the way the lowering
// writes them (x copied into X slots): one at a fixed centre, optionally coloured through
// s[1..3], and one whose radius and centre height are the parameters a[1], a[2]; a camera
// looking down -z whose centre pixel ray is the z axis; the closed-form entry of a ray, and a
// check of every pixel of a render against it.
#pragma once

#include <gtest/gtest.h>

#include <cmath>

#include "hfc/ir/ir.h"
#include "render/camera.h"
#include "render/frame.h"
#include "render/scene.h"
#include "render/vec.h"

namespace frep::test {

// Copies x into X slots; returns |x - c|^2 with c's components given as values.
inline hfc::ValueId squaredDistance(hfc::Builder& b, const hfc::ValueId c[3]) {
  int xs = b.newArray("x", 3, hfc::SlotRole::X);
  for (int i = 0; i < 3; ++i) b.store(xs + i, b.input(i));
  hfc::ValueId sum = hfc::kNoValue;
  for (int i = 0; i < 3; ++i) {
    hfc::ValueId d2 = b.sq(b.sub(b.load(xs + i), c[i]));
    sum = (i == 0) ? d2 : b.add(sum, d2);
  }
  return sum;
}

// s[1..3] = rgb (sDim 3), or no attributes (sDim 1).
inline void setColour(hfc::Builder& b, hfc::Program& p, const Vec3* rgb) {
  if (!rgb) {
    p.sDim = 1;
    return;
  }
  p.sDim = 3;
  int ss = b.newArray("s", 3, hfc::SlotRole::S);
  for (int k = 0; k < 3; ++k) {
    b.store(ss + k, b.constant((*rgb)[k]));
    p.attrSlots.push_back(ss + k);
  }
}

// f = r^2 - |x - c|^2 (inside >= 0). With colour: s[1..3] = rgb.
inline hfc::Program sphereProgram(Vec3 c, double r, const Vec3* rgb = nullptr) {
  hfc::Program p;
  hfc::Builder b(p);
  p.xDim = 3;
  p.aDim = 1;
  const hfc::ValueId cv[3] = {b.constant(c[0]), b.constant(c[1]), b.constant(c[2])};
  hfc::ValueId sum = squaredDistance(b, cv);
  p.result = b.sub(b.constant(r * r), sum);
  setColour(b, p, rgb);
  return p;
}

// f = a[1]^2 - |x - (0, a[2], 0)|^2; coloured: red through s[1..3].
inline hfc::Program paramSphereProgram(bool coloured = false) {
  hfc::Program p;
  hfc::Builder b(p);
  p.xDim = 3;
  p.aDim = 2;
  const hfc::ValueId cv[3] = {b.constant(0), b.param(1), b.constant(0)};
  hfc::ValueId sum = squaredDistance(b, cv);
  hfc::ValueId r = b.param(0);
  p.result = b.sub(b.mul(r, r), sum);
  const Vec3 red{1, 0, 0};
  setColour(b, p, coloured ? &red : nullptr);
  return p;
}

// Camera at (0, 0, dist) looking at the origin, odd image size so the centre pixel's ray is
// exactly the -z axis; box [-2, 2]^3.
inline Scene axisScene(int size, float dist = 10.0f) {
  Scene s;
  s.width = s.height = size;
  s.boxMin = {-2, -2, -2};
  s.boxMax = {2, 2, 2};
  s.camera.autoFrame = false;
  s.camera.eye = {0, 0, dist};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.camera.fovDeg = 30.0f;
  return s;
}

// Closed-form first entry of the ray o + t d (unit d) into the sphere; false on a miss.
// chord: the length of the ray's path inside the sphere.
inline bool sphereEntry(Vec3 o, Vec3 d, Vec3 c, double r, double& t, double& chord) {
  double oc[3] = {double(o[0]) - c[0], double(o[1]) - c[1], double(o[2]) - c[2]};
  // d is unit only to float precision: solve a t^2 + 2 b t + q = 0 with a = |d|^2.
  double a = double(d[0]) * d[0] + double(d[1]) * d[1] + double(d[2]) * d[2];
  double b = oc[0] * d[0] + oc[1] * d[1] + oc[2] * d[2];
  double q = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - r * r;
  double disc = b * b - a * q;
  if (disc < 0) return false;
  double s = std::sqrt(disc);
  t = (-b - s) / a;
  chord = 2 * s / a;
  return true;
}

// How close a render of a sphere must be to the closed form.
struct SphereTolerance {
  double depth;      // |depth - t|, world units
  double normalDeg;  // angle to the exact normal
  float normalComp;  // each component's difference from the exact normal
};

// Checks every pixel of a render of the sphere (centre c, radius r) against the closed form:
// misses are misses with the miss layers (depth inf, normal 0); rays whose path inside is
// shorter than two sign-search steps may be stepped over (the method's known limit) and are
// left out; every other ray hits at the closed-form depth with the exact unit normal, at
// least one step and opaque colour. Returns the number of hits checked.
inline int checkSphere(const Scene& s, const Frame& f, Vec3 c, double r,
                       const SphereTolerance& tol) {
  const CameraFrame cam = cameraFrame(s);
  int hits = 0;
  for (int py = 0; py < s.height; ++py) {
    for (int px = 0; px < s.width; ++px) {
      const size_t i = static_cast<size_t>(py) * s.width + px;
      const Vec3 d = primaryDirection(cam, px, py, s.width, s.height);
      double t = 0, chord = 0;
      const bool exact = sphereEntry(cam.eye, d, c, r, t, chord);
      SCOPED_TRACE(testing::Message() << "pixel " << px << "," << py);
      if (!exact) {
        EXPECT_EQ(f.hit[i], 0.0f);
        EXPECT_TRUE(std::isinf(f.depth[i]));
        for (int k = 0; k < 3; ++k) EXPECT_EQ(f.normal[3 * i + k], 0.0f);
        continue;
      }
      if (chord < 2.0 * s.method.step) continue;
      EXPECT_EQ(f.hit[i], 1.0f);
      if (f.hit[i] != 1.0f) continue;
      ++hits;
      EXPECT_NEAR(f.depth[i], t, tol.depth);
      const Vec3 p = cam.eye + d * static_cast<float>(t);
      const Vec3 n = safeNormalize(p - c);
      const Vec3 got{f.normal[3 * i], f.normal[3 * i + 1], f.normal[3 * i + 2]};
      EXPECT_NEAR(glm::dot(got, got), 1.0f, 1e-5f);
      EXPECT_GT(glm::dot(got, n), std::cos(tol.normalDeg * M_PI / 180.0));
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], n[k], tol.normalComp);
      EXPECT_GE(f.steps[i], 1.0f);
      EXPECT_EQ(f.color[4 * i + 3], 1.0f);
    }
  }
  return hits;
}

}  // namespace frep::test

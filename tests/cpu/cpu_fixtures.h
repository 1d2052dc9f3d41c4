// Hand-built models and scenes for the CPU renderer tests: spheres written with hfc::Builder
// the way the lowering writes them (x copied into X slots), optionally with a colour in
// s[1..3], and a camera looking down -z whose centre pixel ray is the z axis.
#pragma once

#include <cmath>

#include "frep/scene/scene.h"
#include "hfc/ir/ir.h"

namespace frep::cpu::test {

// f = r^2 - |x - c|^2 (inside >= 0). With colour: s[1..3] = rgb.
inline hfc::Program sphereProgram(Vec3 c, double r, const Vec3* rgb = nullptr) {
  hfc::Program p;
  hfc::Builder b(p);
  p.xDim = 3;
  p.aDim = 1;
  int xs = b.newArray("x", 3, hfc::SlotRole::X);
  for (int i = 0; i < 3; ++i) b.store(xs + i, b.input(i));
  hfc::ValueId sum = hfc::kNoValue;
  for (int i = 0; i < 3; ++i) {
    hfc::ValueId d = b.sub(b.load(xs + i), b.constant(c[i]));
    hfc::ValueId d2 = b.sq(d);
    sum = (i == 0) ? d2 : b.add(sum, d2);
  }
  p.result = b.sub(b.constant(r * r), sum);
  if (rgb) {
    p.sDim = 3;
    int ss = b.newArray("s", 3, hfc::SlotRole::S);
    for (int k = 0; k < 3; ++k) {
      b.store(ss + k, b.constant((*rgb)[k]));
      p.attrSlots.push_back(ss + k);
    }
  } else {
    p.sDim = 1;
  }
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

}  // namespace frep::cpu::test

// The first-hit pass computes a packet's primary directions in one vectorised loop
// (primaryDirections); everything else (the secondary pass, the GPU's formula, the tests'
// closed forms) uses primaryDirection. Built with the renderer's floating-point flags, the
// two must agree bit for bit on every pixel, for square and wide images and any camera.
#include <gtest/gtest.h>

#include <vector>

#include "render/camera.h"

namespace frep {
namespace {

TEST(PrimaryDirections, VectorLoopMatchesTheScalarFormulaBitForBit) {
  struct Case {
    int w, h;
    Vec3 eye, target;
    float fov;
  };
  const Case cases[] = {{256, 256, {0, 6, 14}, {0, -1, 0}, 40},
                        {317, 123, {15, 11, 24}, {0, -0.3f, 0}, 25},
                        {64, 200, {-3, 2, -9}, {1, 1, 1}, 70}};
  for (const Case& c : cases) {
    Scene s;
    s.width = c.w, s.height = c.h;
    s.camera.autoFrame = false;
    s.camera.eye = c.eye, s.camera.target = c.target, s.camera.fovDeg = c.fov;
    const CameraFrame f = cameraFrame(s);
    std::vector<int> px(c.w), py(c.w);
    std::vector<float> dx(c.w), dy(c.w), dz(c.w);
    for (int y = 0; y < c.h; ++y) {
      for (int x = 0; x < c.w; ++x) px[x] = x, py[x] = y;
      primaryDirections(f, px.data(), py.data(), c.w, c.w, c.h, dx.data(), dy.data(), dz.data());
      for (int x = 0; x < c.w; ++x) {
        const Vec3 d = primaryDirection(f, x, y, c.w, c.h);
        ASSERT_EQ(dx[x], d[0]) << c.w << "x" << c.h << " pixel " << x << "," << y;
        ASSERT_EQ(dy[x], d[1]) << c.w << "x" << c.h << " pixel " << x << "," << y;
        ASSERT_EQ(dz[x], d[2]) << c.w << "x" << c.h << " pixel " << x << "," << y;
      }
    }
  }
}

}  // namespace
}  // namespace frep

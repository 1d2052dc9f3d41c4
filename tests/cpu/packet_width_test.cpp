// The user geometry callbacks give the same answer whatever packet width Embree calls them
// with: the same rays traced with rtcIntersect1, 4, 8 and 16 (and rtcOccluded*) hit at the
// same t with the same normal; lanes that are off or miss the box are left alone.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cpu/approx_kernel.h"
#include "cpu/embree_device.h"
#include "cpu/user_geometry.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "tests/renderer/sphere_fixtures.h"

namespace frep::cpu::test {
namespace {

using frep::test::axisScene;
using frep::test::sphereProgram;

struct Result {
  bool hit = false;
  float t = 0, nx = 0, ny = 0, nz = 0;
};

struct Rays {
  std::vector<Vec3> o, d;
};

// 64 rays from the camera: a fan over the sphere, some missing it, some missing the box.
Rays makeRays() {
  Scene s = axisScene(8, 6.0f);
  s.camera.fovDeg = 50.0f;
  CameraFrame cam = cameraFrame(s);
  Rays r;
  for (int py = 0; py < 8; ++py)
    for (int px = 0; px < 8; ++px) {
      r.o.push_back(cam.eye);
      r.d.push_back(primaryDirection(cam, px, py, 8, 8));
    }
  return r;
}

template <int N, typename RayHitN>
std::vector<Result> traceN(RTCScene scene, TraceContext& tc, const Rays& rays,
                           void (*fn)(const int*, RTCScene, RTCIntersectContext*, RayHitN*)) {
  std::vector<Result> out(rays.o.size());
  for (size_t base = 0; base < rays.o.size(); base += N) {
    RayHitN rh;
    alignas(64) int valid[N];
    for (int j = 0; j < N; ++j) {
      size_t i = base + j;
      // Every third lane of the first packet is switched off: it must stay untouched.
      valid[j] = (base == 0 && j % 3 == 2) ? 0 : -1;
      rh.ray.org_x[j] = rays.o[i][0], rh.ray.org_y[j] = rays.o[i][1],
      rh.ray.org_z[j] = rays.o[i][2];
      rh.ray.dir_x[j] = rays.d[i][0], rh.ray.dir_y[j] = rays.d[i][1],
      rh.ray.dir_z[j] = rays.d[i][2];
      rh.ray.tnear[j] = 0.0f;
      rh.ray.tfar[j] = INFINITY;
      rh.ray.time[j] = 0.0f;
      rh.ray.mask[j] = 0xFFFFFFFFu;
      rh.ray.id[j] = static_cast<unsigned>(i);
      rh.ray.flags[j] = 0;
      rh.hit.geomID[j] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][j] = RTC_INVALID_GEOMETRY_ID;
    }
    fn(valid, scene, &tc.context, &rh);
    for (int j = 0; j < N; ++j) {
      Result& r = out[base + j];
      if (!valid[j]) {
        EXPECT_EQ(rh.hit.geomID[j], RTC_INVALID_GEOMETRY_ID);
        EXPECT_EQ(rh.ray.tfar[j], INFINITY);
        r.hit = false;
        r.t = -1;  // marks "not traced"
        continue;
      }
      r.hit = rh.hit.geomID[j] != RTC_INVALID_GEOMETRY_ID;
      r.t = rh.ray.tfar[j];
      r.nx = rh.hit.Ng_x[j], r.ny = rh.hit.Ng_y[j], r.nz = rh.hit.Ng_z[j];
    }
  }
  return out;
}

std::vector<Result> trace1(RTCScene scene, TraceContext& tc, const Rays& rays) {
  std::vector<Result> out(rays.o.size());
  for (size_t i = 0; i < rays.o.size(); ++i) {
    RTCRayHit rh{};
    rh.ray.org_x = rays.o[i][0], rh.ray.org_y = rays.o[i][1], rh.ray.org_z = rays.o[i][2];
    rh.ray.dir_x = rays.d[i][0], rh.ray.dir_y = rays.d[i][1], rh.ray.dir_z = rays.d[i][2];
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = INFINITY;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.id = static_cast<unsigned>(i);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &tc.context, &rh);
    out[i].hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    out[i].t = rh.ray.tfar;
    out[i].nx = rh.hit.Ng_x, out[i].ny = rh.hit.Ng_y, out[i].nz = rh.hit.Ng_z;
  }
  return out;
}

class PacketWidth : public testing::Test {
 protected:
  PacketWidth()
      : program_(sphereProgram({0.1f, 0.2f, -0.1f}, 1.2)),
        kernel_(program_),
        scene_(device_, {-2, -2, -2}, {2, 2, 2}) {
    initTraceContext(tc_, kernel_, steps_, 64);
  }
  hfc::Program program_;
  ApproxKernel kernel_;
  EmbreeDevice device_;
  ModelScene scene_;
  TraceContext tc_;
  int steps_[64] = {};
};

TEST_F(PacketWidth, SameHitsForN1_4_8_16) {
  Rays rays = makeRays();
  std::vector<Result> r1 = trace1(scene_.get(), tc_, rays);
  std::vector<int> steps1(steps_, steps_ + 64);
  std::vector<Result> r4 = traceN<4, RTCRayHit4>(scene_.get(), tc_, rays, &rtcIntersect4);
  std::vector<Result> r8 = traceN<8, RTCRayHit8>(scene_.get(), tc_, rays, &rtcIntersect8);
  std::vector<Result> r16 = traceN<16, RTCRayHit16>(scene_.get(), tc_, rays, &rtcIntersect16);
  device_.check("tracing");
  int hits = 0, misses = 0;
  for (size_t i = 0; i < rays.o.size(); ++i) {
    SCOPED_TRACE(testing::Message() << "ray " << i);
    hits += r1[i].hit;
    misses += !r1[i].hit;
    for (const auto* r : {&r4, &r8, &r16}) {
      const Result& q = (*r)[i];
      if (q.t == -1) continue;  // lane switched off in that run
      ASSERT_EQ(q.hit, r1[i].hit);
      if (!q.hit) continue;
      EXPECT_NEAR(q.t, r1[i].t, 1e-6f * r1[i].t);
      EXPECT_NEAR(q.nx, r1[i].nx, 1e-5f);
      EXPECT_NEAR(q.ny, r1[i].ny, 1e-5f);
      EXPECT_NEAR(q.nz, r1[i].nz, 1e-5f);
    }
  }
  EXPECT_GT(hits, 5);
  EXPECT_GT(misses, 5);
  // Steps reach the context through ray ids for every width.
  for (int i = 0; i < 64; ++i) EXPECT_EQ(steps_[i], steps1[i]) << "ray " << i;
}

TEST_F(PacketWidth, OccludedAgreesWithIntersect) {
  Rays rays = makeRays();
  std::vector<Result> r1 = trace1(scene_.get(), tc_, rays);
  for (size_t base = 0; base < rays.o.size(); base += 16) {
    RTCRay16 ray;
    alignas(64) int valid[16];
    for (int j = 0; j < 16; ++j) {
      size_t i = base + j;
      valid[j] = -1;
      ray.org_x[j] = rays.o[i][0], ray.org_y[j] = rays.o[i][1], ray.org_z[j] = rays.o[i][2];
      ray.dir_x[j] = rays.d[i][0], ray.dir_y[j] = rays.d[i][1], ray.dir_z[j] = rays.d[i][2];
      ray.tnear[j] = 0.0f;
      ray.tfar[j] = INFINITY;
      ray.time[j] = 0.0f;
      ray.mask[j] = 0xFFFFFFFFu;
      ray.id[j] = static_cast<unsigned>(i);
      ray.flags[j] = 0;
    }
    rtcOccluded16(valid, scene_.get(), &tc_.context, &ray);
    for (int j = 0; j < 16; ++j)
      EXPECT_EQ(ray.tfar[j] == -INFINITY, r1[base + j].hit) << "ray " << base + j;
  }
  // A shadow ray that stops short of the sphere (tfar) is not occluded.
  RTCRay ray{};
  ray.org_x = 0, ray.org_y = 0, ray.org_z = 6;
  ray.dir_z = -1;
  ray.tnear = 0;
  ray.tfar = 3.0f;  // the sphere starts near z = 1.1, t = 4.9
  ray.mask = 0xFFFFFFFFu;
  rtcOccluded1(scene_.get(), &tc_.context, &ray);
  EXPECT_EQ(ray.tfar, 3.0f);
  ray.tfar = INFINITY;
  rtcOccluded1(scene_.get(), &tc_.context, &ray);
  EXPECT_EQ(ray.tfar, -INFINITY);
}

TEST(EmbreeErrors, TranslatedToRenderError) {
  EmbreeDevice device;
  RTCGeometry g = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetGeometryUserPrimitiveCount(g, 1);  // not a user geometry: invalid operation
  rtcReleaseGeometry(g);
  try {
    device.check("test");
    FAIL() << "no error recorded";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("Embree: test: invalid operation"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(device.check("after"));  // cleared
}

}  // namespace
}  // namespace frep::cpu::test

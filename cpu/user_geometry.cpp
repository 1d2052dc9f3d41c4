// Bounds, intersect and occluded callbacks of the model geometry. Every lane of a packet
// arrives (one primitive spans the box), so each lane is clipped to the box here; the
// active lanes go to the kernel as one RayBatch whatever N Embree chose (1, 4, 8 or 16).
#include "cpu/user_geometry.h"

#include <algorithm>
#include <cmath>

#include "render/camera.h"

namespace frep::cpu {

namespace {

void boundsFunc(const RTCBoundsFunctionArguments* args) {
  const auto* box = static_cast<const ModelScene::Box*>(args->geometryUserPtr);
  RTCBounds* b = args->bounds_o;
  b->lower_x = box->lo[0], b->lower_y = box->lo[1], b->lower_z = box->lo[2];
  b->upper_x = box->hi[0], b->upper_y = box->hi[1], b->upper_z = box->hi[2];
}

// Gathers the valid lanes that overlap the box into `rays`; lane[j] is the packet index.
int gatherLanes(const int* valid, RTCRayN* ray, unsigned N, const ModelScene::Box& box,
                RayBatch& rays, int* lane, TraceContext* tc) {
  rays.n = 0;
  rays.haveSpans = tc->spans != nullptr;
  // every lane clipped at once (the packet is in structure-of-arrays form)
  const int n = static_cast<int>(std::min<unsigned>(N, kMaxLanes));
  float t0[kMaxLanes], t1[kMaxLanes];
  clipToBoxes(n, &RTCRayN_org_x(ray, N, 0), &RTCRayN_org_y(ray, N, 0), &RTCRayN_org_z(ray, N, 0),
              &RTCRayN_dir_x(ray, N, 0), &RTCRayN_dir_y(ray, N, 0), &RTCRayN_dir_z(ray, N, 0),
              box.lo, box.hi, t0, t1);
  for (int i = 0; i < n; ++i) {
    if (valid[i] != -1) continue;
    const bool overlap = t0[i] <= t1[i];
    const float a = std::max(t0[i], RTCRayN_tnear(ray, N, i));
    const float b = std::min(t1[i], RTCRayN_tfar(ray, N, i));
    if (!overlap || !(a <= b)) {
      const unsigned id = RTCRayN_id(ray, N, i);
      if (tc->steps && id < static_cast<unsigned>(tc->stepsSize)) tc->steps[id] = 0;
      continue;
    }
    const int j = rays.n++;
    lane[j] = i;
    if (tc->spans) {
      const unsigned id = RTCRayN_id(ray, N, i);
      const bool known = id < static_cast<unsigned>(tc->stepsSize);
      rays.spans[j] = known ? tc->spans[id] : nullptr;
      rays.nSpans[j] = known ? tc->nSpans[id] : -1;  // -1: the kernel finds them
    }
    rays.ox[j] = RTCRayN_org_x(ray, N, i), rays.oy[j] = RTCRayN_org_y(ray, N, i);
    rays.oz[j] = RTCRayN_org_z(ray, N, i);
    rays.dx[j] = RTCRayN_dir_x(ray, N, i), rays.dy[j] = RTCRayN_dir_y(ray, N, i);
    rays.dz[j] = RTCRayN_dir_z(ray, N, i);
    rays.t0[j] = a, rays.t1[j] = b;
  }
  return rays.n;
}

void intersectFunc(const RTCIntersectFunctionNArguments* args) {
  const auto* box = static_cast<const ModelScene::Box*>(args->geometryUserPtr);
  auto* tc = reinterpret_cast<TraceContext*>(args->context);
  const unsigned N = args->N;
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, N);
  RayBatch rays;
  int lane[kMaxLanes];
  if (gatherLanes(args->valid, ray, N, *box, rays, lane, tc) == 0) return;
  rays.deferRefine = tc->pending != nullptr;
  tc->kernel->intersect(rays);
  for (int j = 0; j < rays.n; ++j) {
    const unsigned i = static_cast<unsigned>(lane[j]);
    const unsigned id = RTCRayN_id(ray, N, i);
    const bool inRange = id < static_cast<unsigned>(tc->stepsSize);
    if (tc->steps && inRange) tc->steps[id] = rays.steps[j];
    if (!rays.hit[j] || !(rays.t[j] <= RTCRayN_tfar(ray, N, i))) continue;
    if (rays.deferRefine) {
      if (!inRange) continue;  // nowhere to keep the bracket: no hit reported
      tc->pending[id] = {rays.a[j], rays.fa[j], rays.fb[j]};
      rays.nx[j] = rays.ny[j] = rays.nz[j] = 0.0f;
    }
    RTCRayN_tfar(ray, N, i) = rays.t[j];
    RTCHitN_Ng_x(hit, N, i) = rays.nx[j];
    RTCHitN_Ng_y(hit, N, i) = rays.ny[j];
    RTCHitN_Ng_z(hit, N, i) = rays.nz[j];
    RTCHitN_u(hit, N, i) = static_cast<float>(rays.steps[j]);
    RTCHitN_v(hit, N, i) = 0.0f;
    RTCHitN_primID(hit, N, i) = args->primID;
    RTCHitN_geomID(hit, N, i) = args->geomID;
    RTCHitN_instID(hit, N, i, 0) = args->context->instID[0];
  }
}

void occludedFunc(const RTCOccludedFunctionNArguments* args) {
  const auto* box = static_cast<const ModelScene::Box*>(args->geometryUserPtr);
  auto* tc = reinterpret_cast<TraceContext*>(args->context);
  const unsigned N = args->N;
  RayBatch rays;
  int lane[kMaxLanes];
  if (gatherLanes(args->valid, args->ray, N, *box, rays, lane, tc) == 0) return;
  rays.anyHit = true;
  tc->kernel->intersect(rays);
  for (int j = 0; j < rays.n; ++j)
    if (rays.hit[j]) RTCRayN_tfar(args->ray, N, static_cast<unsigned>(lane[j])) = -INFINITY;
}

}  // namespace

void initTraceContext(TraceContext& tc, SurfaceKernel& kernel, int* steps, int stepsSize,
                      bool coherent) {
  rtcInitIntersectContext(&tc.context);
  tc.context.flags =
      coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  tc.kernel = &kernel;
  tc.steps = steps;
  tc.stepsSize = stepsSize;
}

ModelScene::ModelScene(EmbreeDevice& device, Vec3 boxMin, Vec3 boxMax) : box_{boxMin, boxMax} {
  scene_ = rtcNewScene(device.get());
  device.check("creating the scene");
  RTCGeometry geom = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_USER);
  device.check("creating the model geometry");
  rtcSetGeometryUserPrimitiveCount(geom, 1);
  rtcSetGeometryUserData(geom, &box_);
  rtcSetGeometryBoundsFunction(geom, &boundsFunc, nullptr);
  rtcSetGeometryIntersectFunction(geom, &intersectFunc);
  rtcSetGeometryOccludedFunction(geom, &occludedFunc);
  rtcCommitGeometry(geom);
  geomID_ = rtcAttachGeometry(scene_, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene_);
  device.check("building the scene");
}

ModelScene::~ModelScene() {
  if (scene_) rtcReleaseScene(scene_);
}

}  // namespace frep::cpu

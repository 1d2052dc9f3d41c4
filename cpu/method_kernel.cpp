// Per-lane analytic / interval search for Embree packets (see method_kernel.h).
#include "cpu/method_kernel.h"

namespace frep::cpu {

void MethodKernel::intersect(RayBatch& rays) {
  float px[kMaxLanes], py[kMaxLanes], pz[kMaxLanes], dx[kMaxLanes], dy[kMaxLanes], dz[kMaxLanes];
  float nx[kMaxLanes], ny[kMaxLanes], nz[kMaxLanes];
  int idx[kMaxLanes], m = 0;
  for (int i = 0; i < rays.n; ++i) {
    const Vec3 o{rays.ox[i], rays.oy[i], rays.oz[i]}, d{rays.dx[i], rays.dy[i], rays.dz[i]};
    SearchHit h = search_.find(o, d, rays.t0[i], rays.t1[i], false, false);
    rays.hit[i] = h.hit;
    rays.t[i] = h.t;
    rays.steps[i] = h.steps;
    rays.nx[i] = rays.ny[i] = rays.nz[i] = 0.0f;
    stats_.searchSteps += h.steps;
    if (!h.hit || rays.anyHit) continue;
    px[m] = o[0] + h.t * d[0], py[m] = o[1] + h.t * d[1], pz[m] = o[2] + h.t * d[2];
    dx[m] = d[0], dy[m] = d[1], dz[m] = d[2];
    idx[m++] = i;
  }
  if (m == 0) return;
  search_.normals(m, px, py, pz, dx, dy, dz, nx, ny, nz);
  for (int q = 0; q < m; ++q) {
    const int i = idx[q];
    rays.nx[i] = nx[q], rays.ny[i] = ny[q], rays.nz[i] = nz[q];
  }
}

}  // namespace frep::cpu

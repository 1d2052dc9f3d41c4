// Per-lane analytic / interval search for Embree packets (see method_kernel.h).
#include "cpu/method_kernel.h"

namespace frep::cpu {

void MethodKernel::intersect(RayBatch& rays) {
  float px[kMaxLanes], py[kMaxLanes], pz[kMaxLanes], dx[kMaxLanes], dy[kMaxLanes], dz[kMaxLanes];
  float nx[kMaxLanes], ny[kMaxLanes], nz[kMaxLanes];
  int idx[kMaxLanes], m = 0;
  search_.findMany(rays.n, rays.ox, rays.oy, rays.oz, rays.dx, rays.dy, rays.dz, rays.t0, rays.t1,
                   false, rays.hit, rays.t, rays.steps);
  for (int i = 0; i < rays.n; ++i) {
    rays.nx[i] = rays.ny[i] = rays.nz[i] = 0.0f;
    stats_.searchSteps += rays.steps[i];
    if (!rays.hit[i] || rays.anyHit) continue;
    const float t = rays.t[i];
    px[m] = rays.ox[i] + t * rays.dx[i], py[m] = rays.oy[i] + t * rays.dy[i],
    pz[m] = rays.oz[i] + t * rays.dz[i];
    dx[m] = rays.dx[i], dy[m] = rays.dy[i], dz[m] = rays.dz[i];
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

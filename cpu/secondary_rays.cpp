// Shadows, reflection, refraction and the final combination for one pixel at a time
// (docs/secondary_rays.md is the specification; the GPU passes follow the same page).
//
// The reflection chain beyond the first bounce (reflection_depth >= 2), which the page
// words as "the chain continues from q with the same rule (weight multiplied by
// m.reflectivity)", is computed as colour(q) = (1 - m.reflectivity) local(q) +
// m.reflectivity colour(next bounce), ending in local(q) when the depth is spent or in the
// environment on a miss.
#include "cpu/secondary_rays.h"

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "cpu/user_geometry.h"
#include "frep/scene/shading.h"

namespace frep::cpu {

namespace {

struct EntryHit {
  bool hit = false;
  float t = 0;
  Vec3 n{0, 0, 0};
};

Vec3 reflectDir(Vec3 d, Vec3 n) { return sub(d, scale(n, 2.0f * dot(d, n))); }

// GLSL refract(I, N, eta); the zero vector on total internal reflection.
Vec3 refractDir(Vec3 i, Vec3 n, float eta) {
  const float c = dot(n, i);
  const float k = 1.0f - eta * eta * (1.0f - c * c);
  if (k < 0.0f) return {0, 0, 0};
  return sub(scale(i, eta), scale(n, eta * c + std::sqrt(k)));
}

class PixelShader {
 public:
  PixelShader(const SecondaryWorker& w, const SecondaryJob& job)
      : w_(w), job_(job), s_(*job.scene), m_(job.scene->material),
        eps_(std::max(10.0f * job.scene->method.tolerance, 1e-3f)) {
    initTraceContext(tc_, *w.kernel, nullptr, 0, false);
  }

  void shadePixel(size_t pix, int px, int py) {
    Frame& fr = *job_.frame;
    const Vec3 d = primaryDirection(job_.camera, px, py, s_.width, s_.height);
    const Vec3 o = job_.camera.eye;
    const float t = fr.depth[pix];
    const Vec3 p{o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]};
    const Vec3 n{fr.normal[3 * pix], fr.normal[3 * pix + 1], fr.normal[3 * pix + 2]};
    const Vec3 nf = dot(n, d) < 0 ? n : scale(n, -1.0f);
    const Vec3 base = baseColor(p);

    bool shadowed[64] = {};
    const size_t nl = std::min<size_t>(s_.lights.size(), 64);
    if (s_.shadows)
      for (size_t i = 0; i < nl; ++i) shadowed[i] = occluded(p, nf, s_.lights[i].position);
    const Vec3 local = shadeBlinnPhong(s_, p, n, d, base, s_.shadows ? shadowed : nullptr);

    const float F0 = std::pow((m_.ior - 1.0f) / (m_.ior + 1.0f), 2.0f);
    const float c = std::clamp(-dot(d, nf), 0.0f, 1.0f);
    const float F = F0 + (1.0f - F0) * std::pow(1.0f - c, 5.0f);
    const float kr = m_.reflectivity + m_.transparency * F;
    const float kt = m_.transparency * (1.0f - F);
    const float kl = std::max(0.0f, 1.0f - m_.reflectivity - m_.transparency);
    Vec3 reflected = local, refracted = local;
    if (s_.reflectionDepth >= 1 && (m_.reflectivity > 0 || m_.transparency > 0))
      reflected = reflectedColor(p, d, nf, 1);
    if (s_.refractionDepth >= 1 && m_.transparency > 0) refracted = refractedColor(p, d, nf);
    for (int k = 0; k < 3; ++k)
      fr.color[4 * pix + k] =
          std::clamp(kl * local[k] + kr * reflected[k] + kt * refracted[k], 0.0f, 1.0f);
  }

 private:
  Vec3 baseColor(Vec3 q) {
    if (!job_.modelColor) return m_.color;
    float r, g, b;
    w_.search->colors(&q[0], &q[1], &q[2], &r, &g, &b, 1);
    return {std::clamp(r, 0.0f, 1.0f), std::clamp(g, 0.0f, 1.0f), std::clamp(b, 0.0f, 1.0f)};
  }

  Vec3 environment(Vec3 dir) const { return environmentColor(*job_.env, normalize(dir)); }

  // Shadow ray: origin p + eps nf towards the light, range [eps, |L - p|].
  bool occluded(Vec3 p, Vec3 nf, Vec3 lightPos) {
    const Vec3 toL = sub(lightPos, p);
    const float dist = std::sqrt(dot(toL, toL));
    const Vec3 l = normalize(toL);
    const Vec3 o = addv(p, scale(nf, eps_));
    RTCRay ray;
    ray.org_x = o[0], ray.org_y = o[1], ray.org_z = o[2];
    ray.dir_x = l[0], ray.dir_y = l[1], ray.dir_z = l[2];
    ray.tnear = eps_;
    ray.tfar = dist;
    ray.time = 0, ray.mask = 0xFFFFFFFFu, ray.id = 0, ray.flags = 0;
    if (!(eps_ <= dist)) return false;
    rtcOccluded1(job_.rtcScene, &tc_.context, &ray);
    return ray.tfar < 0.0f;
  }

  // The first entry along o + t dir, t >= 0, through the model geometry.
  EntryHit trace(Vec3 o, Vec3 dir) {
    RTCRayHit rh;
    rh.ray.org_x = o[0], rh.ray.org_y = o[1], rh.ray.org_z = o[2];
    rh.ray.dir_x = dir[0], rh.ray.dir_y = dir[1], rh.ray.dir_z = dir[2];
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = INFINITY;
    rh.ray.time = 0, rh.ray.mask = 0xFFFFFFFFu, rh.ray.id = 0, rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(job_.rtcScene, &tc_.context, &rh);
    EntryHit h;
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return h;
    h.hit = true;
    h.t = rh.ray.tfar;
    h.n = {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z};
    return h;
  }

  // Local Blinn-Phong at a secondary hit (no shadows, no further rays).
  Vec3 localAt(Vec3 q, Vec3 nq, Vec3 dir) { return shadeBlinnPhong(s_, q, nq, dir, baseColor(q)); }

  Vec3 reflectedColor(Vec3 p, Vec3 d, Vec3 nf, int level) {
    const Vec3 r = normalize(reflectDir(d, nf));
    const Vec3 o = addv(p, scale(nf, eps_));
    const EntryHit h = trace(o, r);
    if (!h.hit) return environment(r);
    const Vec3 q = addv(o, scale(r, h.t));
    const Vec3 local = localAt(q, h.n, r);
    if (level >= s_.reflectionDepth || m_.reflectivity <= 0.0f) return local;
    const Vec3 nqf = dot(h.n, r) < 0 ? h.n : scale(h.n, -1.0f);
    const Vec3 next = reflectedColor(q, r, nqf, level + 1);
    return addv(scale(local, 1.0f - m_.reflectivity), scale(next, m_.reflectivity));
  }

  Vec3 refractedColor(Vec3 p, Vec3 d, Vec3 nf) {
    const Vec3 t1 = refractDir(d, nf, 1.0f / m_.ior);
    if (dot(t1, t1) == 0.0f) return environment(reflectDir(d, nf));  // only when ior < 1
    const Vec3 o = sub(p, scale(nf, eps_));
    float ta, tb;
    if (!clipToBox(o, t1, s_.boxMin, s_.boxMax, ta, tb)) return environment(t1);
    const SearchHit ex = w_.search->find(o, t1, ta, tb, true, true);
    if (!ex.hit) return environment(t1);
    const Vec3 q = addv(o, scale(t1, ex.t));
    const Vec3 n2 = ex.n;
    const Vec3 inward = scale(n2, -1.0f);
    Vec3 t2 = refractDir(t1, inward, m_.ior);
    if (dot(t2, t2) == 0.0f) return environment(reflectDir(t1, inward));  // TIR
    t2 = normalize(t2);
    const Vec3 o2 = addv(q, scale(n2, eps_));
    const EntryHit h = trace(o2, t2);
    if (!h.hit) return environment(t2);
    return localAt(addv(o2, scale(t2, h.t)), h.n, t2);
  }

  const SecondaryWorker& w_;
  const SecondaryJob& job_;
  const Scene& s_;
  const Material& m_;
  const float eps_;
  TraceContext tc_;
};

}  // namespace

bool wantsSecondaryRays(const Scene& s) {
  const Material& m = s.material;
  return s.shadows || (s.reflectionDepth >= 1 && (m.reflectivity > 0 || m.transparency > 0)) ||
         (s.refractionDepth >= 1 && m.transparency > 0);
}

void shadeSecondary(const std::vector<SecondaryWorker>& workers, const SecondaryJob& job) {
  const int w = job.scene->width, h = job.scene->height;
  constexpr int kRows = 4;  // rows per work item
  const int items = (h + kRows - 1) / kRows;
  std::atomic<int> next{0};
  std::mutex errorMutex;
  std::exception_ptr error;
  auto worker = [&](const SecondaryWorker* sw) {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    try {
      PixelShader shader(*sw, job);
      for (int it = next.fetch_add(1); it < items; it = next.fetch_add(1))
        for (int py = it * kRows; py < std::min(h, (it + 1) * kRows); ++py)
          for (int px = 0; px < w; ++px) {
            const size_t pix = static_cast<size_t>(py) * w + px;
            if (job.frame->hit[pix] != 0.0f) shader.shadePixel(pix, px, py);
          }
    } catch (...) {
      next = items;
      std::lock_guard<std::mutex> lock(errorMutex);
      if (!error) error = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  const int n = std::min<int>(static_cast<int>(workers.size()), items);
  for (int i = 0; i < n; ++i) threads.emplace_back(worker, &workers[i]);
  for (auto& th : threads) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace frep::cpu

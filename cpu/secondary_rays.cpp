// Shadows, reflection, refraction and the final combination (docs/secondary_rays.md is the
// specification; the GPU passes follow the same page), a block of rows at a time and stage by
// stage: every stage's rays go through Embree in 16-wide packets and their hits are refined
// and coloured together (one evaluator call per Newton iteration for the whole block, as the
// first-hit pass does), so the per-call cost of the batch evaluator is shared.
//
// The reflection chain beyond the first bounce (reflection_depth >= 2), which the page
// words as "the chain continues from q with the same rule (weight multiplied by
// m.reflectivity)", is computed as colour(q) = (1 - m.reflectivity) local(q) +
// m.reflectivity colour(next bounce), ending in local(q) when the depth is spent or in the
// environment on a miss. The refraction chain (refraction_depth >= 2) follows the same form
// with m.transparency in place of m.reflectivity: each pass goes through the solid, and a hit
// of the ray that left it enters again.
#include "cpu/secondary_rays.h"

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "cpu/skip_proxy.h"
#include "cpu/user_geometry.h"
#include "render/constants.h"
#include "render/shading.h"

namespace frep::cpu {

namespace {

constexpr int kRows = 2;  // rows per work item

Vec3 reflectDir(Vec3 d, Vec3 n) { return d - n * (2.0f * glm::dot(d, n)); }

// GLSL refract(I, N, eta); the zero vector on total internal reflection.
Vec3 refractDir(Vec3 i, Vec3 n, float eta) {
  const float c = glm::dot(n, i);
  const float k = 1.0f - eta * eta * (1.0f - c * c);
  if (k < 0.0f) return {0, 0, 0};
  return i * eta - n * (eta * c + std::sqrt(k));
}

// A set of rays of one stage, and their first entries.
struct RaySet {
  std::vector<Vec3> o, d;
  std::vector<float> tnear, tfar;
  std::vector<int> owner;  // index into the block's pixels
  std::vector<char> hit;
  std::vector<float> t;
  std::vector<Vec3> n;
  void clear() { o.clear(), d.clear(), tnear.clear(), tfar.clear(), owner.clear(); }
  void add(Vec3 oo, Vec3 dd, float tn, float tf, int who) {
    o.push_back(oo), d.push_back(dd), tnear.push_back(tn), tfar.push_back(tf), owner.push_back(who);
  }
  int size() const { return static_cast<int>(o.size()); }
};

class BlockShader {
 public:
  BlockShader(const SecondaryWorker& w, const SecondaryJob& job)
      : w_(w),
        job_(job),
        s_(*job.scene),
        m_(job.scene->material),
        eps_(secondaryRayOffset(job.scene->method.tolerance)) {}

  // Rows [y0, y1) of the full image, the window's columns of them.
  void shadeRows(int y0, int y1) {
    Frame& fr = *job_.frame;
    const PixelWindow& win = job_.window;
    const int w = win.width;
    pix_.clear(), p_.clear(), n_.clear(), d_.clear(), nf_.clear();
    // the primary directions as the first-hit pass computed them (tile_renderer.cpp)
    rowX_.resize(w), rowY_.resize(w);
    for (auto* v : {&rowDx_, &rowDy_, &rowDz_}) v->resize(w);
    for (int px = 0; px < w; ++px) rowX_[px] = win.x + px;
    for (int py = y0; py < y1; ++py) {
      std::fill(rowY_.begin(), rowY_.end(), py);
      primaryDirections(job_.camera, rowX_.data(), rowY_.data(), w, s_.width, s_.height,
                        rowDx_.data(), rowDy_.data(), rowDz_.data());
      for (int px = 0; px < w; ++px) {
        const size_t i = static_cast<size_t>(py - win.y) * w + px;
        if (fr.hit[i] == 0.0f) continue;
        const Vec3 d{rowDx_[px], rowDy_[px], rowDz_[px]};
        const Vec3 o = job_.camera.eye;
        const float t = fr.depth[i];
        const Vec3 n{fr.normal[3 * i], fr.normal[3 * i + 1], fr.normal[3 * i + 2]};
        pix_.push_back(i);
        p_.push_back(o + t * d);
        d_.push_back(d);
        n_.push_back(n);
        nf_.push_back(glm::dot(n, d) < 0 ? n : -n);
      }
    }
    const int np = static_cast<int>(pix_.size());
    if (np == 0) return;

    // local colour with the shadow flags
    baseColors(p_, base_);
    const size_t nl = s_.lights.size();
    shadowed_.assign(static_cast<size_t>(np) * std::max<size_t>(nl, 1), 0);
    if (s_.shadows) {
      for (size_t l = 0; l < nl; ++l) {
        rays_.clear();
        for (int i = 0; i < np; ++i) {
          const Vec3 toL = s_.lights[l].position - p_[i];
          // a light behind the side the shading sees adds nothing: no ray to trace
          const Vec3 ns = glm::dot(n_[i], d_[i]) > 0 ? -n_[i] : n_[i];
          if (!(glm::dot(ns, safeNormalize(toL)) > 0.0f)) continue;
          const float dist = glm::length(toL);
          if (!(eps_ <= dist)) continue;
          rays_.add(p_[i] + nf_[i] * eps_, safeNormalize(toL), eps_, dist, i);
        }
        occludedSet(rays_);
        for (int r = 0; r < rays_.size(); ++r)
          if (rays_.hit[r]) shadowed_[static_cast<size_t>(rays_.owner[r]) * nl + l] = 1;
      }
    }
    local_.resize(np);
    for (int i = 0; i < np; ++i) {
      bool flags[64] = {};
      for (size_t l = 0; l < std::min<size_t>(nl, 64); ++l)
        flags[l] = shadowed_[static_cast<size_t>(i) * nl + l] != 0;
      local_[i] = shadeBlinnPhong(s_, p_[i], n_[i], d_[i], base_[i], s_.shadows ? flags : nullptr);
    }

    reflected_ = local_;
    refracted_ = local_;
    if (s_.reflectionDepth >= 1 && (m_.reflectivity > 0 || m_.transparency > 0))
      reflectionChain(np);
    if (s_.refractionDepth >= 1 && m_.transparency > 0) refraction(np);

    const float F0 = std::pow((m_.ior - 1.0f) / (m_.ior + 1.0f), 2.0f);
    for (int i = 0; i < np; ++i) {
      const float c = std::clamp(-glm::dot(d_[i], nf_[i]), 0.0f, 1.0f);
      const float F = F0 + (1.0f - F0) * std::pow(1.0f - c, 5.0f);
      const float kr = m_.reflectivity + m_.transparency * F;
      const float kt = m_.transparency * (1.0f - F);
      const float kl = std::max(0.0f, 1.0f - m_.reflectivity - m_.transparency);
      for (int k = 0; k < 3; ++k)
        fr.color[4 * pix_[i] + k] = std::clamp(
            kl * local_[i][k] + kr * reflected_[i][k] + kt * refracted_[i][k], 0.0f, 1.0f);
    }
  }

 private:
  Vec3 environment(Vec3 dir) const { return environmentColor(*job_.env, safeNormalize(dir)); }

  // Model colour s[1..3] (clamped) or the material colour at each point.
  void baseColors(const std::vector<Vec3>& q, std::vector<Vec3>& out) {
    const int n = static_cast<int>(q.size());
    out.assign(n, m_.color);
    if (!job_.modelColor || n == 0) return;
    for (auto* v : {&xs_, &ys_, &zs_, &rs_, &gs_, &bs_}) v->resize(n);
    for (int i = 0; i < n; ++i) xs_[i] = q[i][0], ys_[i] = q[i][1], zs_[i] = q[i][2];
    w_.search->colors(xs_.data(), ys_.data(), zs_.data(), rs_.data(), gs_.data(), bs_.data(), n);
    for (int i = 0; i < n; ++i)
      out[i] = {std::clamp(rs_[i], 0.0f, 1.0f), std::clamp(gs_[i], 0.0f, 1.0f),
                std::clamp(bs_[i], 0.0f, 1.0f)};
  }

  // Local Blinn-Phong at secondary hits (no shadows, no further rays): rays r with hit[r].
  void localAtHits(const RaySet& rs, std::vector<Vec3>& out) {
    std::vector<Vec3> q;
    std::vector<int> which;
    for (int r = 0; r < rs.size(); ++r)
      if (rs.hit[r]) q.push_back(rs.o[r] + rs.d[r] * rs.t[r]), which.push_back(r);
    std::vector<Vec3> base;
    baseColors(q, base);
    out.assign(rs.o.size(), Vec3{0, 0, 0});
    for (size_t j = 0; j < which.size(); ++j) {
      const int r = which[j];
      out[r] = shadeBlinnPhong(s_, q[j], rs.n[r], rs.d[r], base[j]);
    }
  }

  static void fillRay(RTCRay16& ray, int j, Vec3 o, Vec3 d, float tn, float tf, unsigned id) {
    ray.org_x[j] = o[0], ray.org_y[j] = o[1], ray.org_z[j] = o[2];
    ray.dir_x[j] = d[0], ray.dir_y[j] = d[1], ray.dir_z[j] = d[2];
    ray.tnear[j] = tn, ray.tfar[j] = tf, ray.time[j] = 0.0f;
    ray.mask[j] = 0xFFFFFFFFu, ray.id[j] = id, ray.flags[j] = 0;
  }

  // With the sign-grid proxy: the packet's spans into the context's arrays (by ray id), and
  // the lanes that cannot hit taken out of the trace. False: nothing left to trace.
  bool prefilter(int* valid, const RTCRay16& ray) {
    if (!job_.entryProxy) return true;
    return job_.entryProxy->prefilter(valid, ray, s_.boxMin, s_.boxMax, s_.method.step,
                                      std::max(s_.method.maxSteps, 1), SkipProxy::Packet::Divergent,
                                      reinterpret_cast<float(*)[2 * kMaxSpans]>(spans_.data()),
                                      nSpans_.data(), static_cast<int>(spans_.size()));
  }

  // Sizes the span arrays for n rays and hands them to the context.
  void useSpans(TraceContext& tc, int n) {
    if (!job_.entryProxy) return;
    spans_.resize(n);
    nSpans_.assign(n, -1);
    tc.spans = reinterpret_cast<const float(*)[2 * kMaxSpans]>(spans_.data());
    tc.nSpans = nSpans_.data();
    tc.stepsSize = n;
  }

  // Shadow rays: hit[r] = blocked.
  void occludedSet(RaySet& rs) {
    const int n = rs.size();
    rs.hit.assign(n, 0);
    TraceContext tc;
    initTraceContext(tc, *w_.kernel, nullptr, 0, false);
    useSpans(tc, n);
    for (int base = 0; base < n; base += 16) {
      RTCRay16 ray;
      alignas(64) int valid[16];
      for (int j = 0; j < 16; ++j) {
        const int r = base + j;
        valid[j] = r < n ? -1 : 0;
        if (r < n)
          fillRay(ray, j, rs.o[r], rs.d[r], rs.tnear[r], rs.tfar[r], r);
        else
          fillRay(ray, j, {0, 0, 0}, {0, 0, 1}, 0, -1, 0);
      }
      if (!prefilter(valid, ray)) continue;
      rtcOccluded16(valid, job_.rtcScene, &tc.context, &ray);
      for (int j = 0; j < 16 && base + j < n; ++j) rs.hit[base + j] = ray.tfar[j] < 0.0f;
    }
  }

  // First entries (t >= tnear), refined together when the kernel can defer.
  void intersectSet(RaySet& rs) {
    const int n = rs.size();
    rs.hit.assign(n, 0);
    rs.t.assign(n, 0.0f);
    rs.n.assign(n, Vec3{0, 0, 0});
    const bool defer = w_.kernel->canDefer();
    pending_.resize(std::max(n, 1));
    TraceContext tc;
    initTraceContext(tc, *w_.kernel, nullptr, 0, false);
    if (defer) tc.pending = pending_.data(), tc.stepsSize = n;
    useSpans(tc, n);
    std::vector<int> deferred;
    for (int base = 0; base < n; base += 16) {
      RTCRayHit16 rh;
      alignas(64) int valid[16];
      for (int j = 0; j < 16; ++j) {
        const int r = base + j;
        valid[j] = r < n ? -1 : 0;
        if (r < n)
          fillRay(rh.ray, j, rs.o[r], rs.d[r], rs.tnear[r], rs.tfar[r], r);
        else
          fillRay(rh.ray, j, {0, 0, 0}, {0, 0, 1}, 0, -1, 0);
        rh.hit.geomID[j] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][j] = RTC_INVALID_GEOMETRY_ID;
      }
      if (prefilter(valid, rh.ray)) rtcIntersect16(valid, job_.rtcScene, &tc.context, &rh);
      for (int j = 0; j < 16 && base + j < n; ++j) {
        if (rh.hit.geomID[j] == RTC_INVALID_GEOMETRY_ID) continue;
        const int r = base + j;
        rs.hit[r] = 1;
        rs.t[r] = rh.ray.tfar[j];
        rs.n[r] = {rh.hit.Ng_x[j], rh.hit.Ng_y[j], rh.hit.Ng_z[j]};
        if (defer) deferred.push_back(r);
      }
    }
    if (deferred.empty()) return;
    const int m = static_cast<int>(deferred.size());
    for (auto* v : {&eox_, &eoy_, &eoz_, &edx_, &edy_, &edz_, &ea_, &efa_, &eb_, &efb_, &et_, &enx_,
                    &eny_, &enz_})
      v->resize(m);
    for (int q = 0; q < m; ++q) {
      const int r = deferred[q];
      eox_[q] = rs.o[r][0], eoy_[q] = rs.o[r][1], eoz_[q] = rs.o[r][2];
      edx_[q] = rs.d[r][0], edy_[q] = rs.d[r][1], edz_[q] = rs.d[r][2];
      ea_[q] = pending_[r].a, efa_[q] = pending_[r].fa, eb_[q] = rs.t[r], efb_[q] = pending_[r].fb;
    }
    EntrySet e{m,           eox_.data(), eoy_.data(), eoz_.data(), edx_.data(),
               edy_.data(), edz_.data(), ea_.data(),  efa_.data(), eb_.data(),
               efb_.data(), et_.data(),  enx_.data(), eny_.data(), enz_.data()};
    w_.kernel->refineEntries(e);
    for (int q = 0; q < m; ++q) {
      const int r = deferred[q];
      rs.t[r] = et_[q];
      rs.n[r] = {enx_[q], eny_[q], enz_[q]};
    }
  }

  // A chain of bounces (docs/secondary_rays.md): per pixel the point, incoming direction and
  // facing normal the next bounce starts from, the weight still to give and the colour so far.
  struct Chain {
    std::vector<Vec3> from, fromD, fromNf, acc;
    std::vector<float> weight;
    std::vector<int> active;
  };
  Chain startChain(int np) const {
    Chain c{p_, d_, nf_, std::vector<Vec3>(np, Vec3{0, 0, 0}), std::vector<float>(np, 1.0f), {}};
    for (int i = 0; i < np; ++i) c.active.push_back(i);
    return c;
  }

  // One level of a chain, after its rays (rays_, owner = pixel) are built: a miss adds
  // w * environment; a hit adds w * local on the last level, else w (1 - rho) local, and the
  // chain goes on from the hit with w *= rho.
  void chainLevel(Chain& c, float rho, bool more) {
    intersectSet(rays_);
    std::vector<Vec3> local;
    localAtHits(rays_, local);
    std::vector<int> next;
    for (int r = 0; r < rays_.size(); ++r) {
      const int i = rays_.owner[r];
      if (!rays_.hit[r]) {
        c.acc[i] += environment(rays_.d[r]) * c.weight[i];
      } else if (!more) {
        c.acc[i] += local[r] * c.weight[i];
      } else {
        c.acc[i] += local[r] * (c.weight[i] * (1.0f - rho));
        c.weight[i] *= rho;
        const Vec3 nq = rays_.n[r];
        c.from[i] = rays_.o[r] + rays_.d[r] * rays_.t[r];
        c.fromD[i] = rays_.d[r];
        c.fromNf[i] = glm::dot(nq, rays_.d[r]) < 0 ? nq : -nq;
        next.push_back(i);
      }
    }
    c.active.swap(next);
  }

  void reflectionChain(int np) {
    Chain c = startChain(np);
    for (int level = 1; !c.active.empty(); ++level) {
      rays_.clear();
      for (int i : c.active) {
        const Vec3 r = safeNormalize(reflectDir(c.fromD[i], c.fromNf[i]));
        rays_.add(c.from[i] + c.fromNf[i] * eps_, r, 0.0f, INFINITY, i);
      }
      chainLevel(c, m_.reflectivity, level < s_.reflectionDepth && m_.reflectivity > 0.0f);
    }
    for (int i = 0; i < np; ++i) reflected_[i] = c.acc[i];
  }

  // The exit brackets of rays inside the solid (fast approx), 16 rays per kernel call with the
  // exit proxy's spans: exitHit_[j] says whether ray j (origin o[j], direction d[j], clipped
  // to [ta[j], tb[j]]) leaves the solid in the box, exitBracket_[j] = {a, f(a), b, f(b)}
  // where it does.
  void exitBrackets(const std::vector<Vec3>& o, const std::vector<Vec3>& d,
                    const std::vector<float>& ta, const std::vector<float>& tb) {
    const int n = static_cast<int>(o.size());
    exitHit_.assign(n, 0);
    exitBracket_.resize(n);
    RayBatch batch;
    int owner[kMaxLanes];
    float spans[kMaxLanes][2 * kMaxSpans];
    int count[kMaxLanes];
    auto flush = [&] {
      if (batch.n == 0) return;
      batch.deferRefine = true;
      batch.seekExit = true;
      batch.haveSpans = job_.exitProxy != nullptr;
      if (batch.haveSpans) {
        job_.exitProxy->spans(batch, spans, count, SkipProxy::Packet::Divergent,
                              3 * s_.method.step);
        for (int j = 0; j < batch.n; ++j) batch.spans[j] = spans[j], batch.nSpans[j] = count[j];
      }
      w_.kernel->intersect(batch);
      for (int j = 0; j < batch.n; ++j) {
        if (!batch.hit[j]) continue;
        exitHit_[owner[j]] = 1;
        exitBracket_[owner[j]] = {batch.a[j], batch.fa[j], batch.t[j], batch.fb[j]};
      }
      batch.n = 0;
    };
    for (int r = 0; r < n; ++r) {
      const int j = batch.n++;
      owner[j] = r;
      batch.ox[j] = o[r][0], batch.oy[j] = o[r][1], batch.oz[j] = o[r][2];
      batch.dx[j] = d[r][0], batch.dy[j] = d[r][1], batch.dz[j] = d[r][2];
      batch.t0[j] = ta[r], batch.t1[j] = tb[r];
      if (batch.n == kMaxLanes) flush();
    }
    flush();
  }

  // The refraction chain: each pass enters the solid at a point, finds the exit and leaves
  // it; the ray that left either misses (environment), or hits the model at q, whose local
  // colour ends the chain when the depth is spent and otherwise takes (1 - transparency) of
  // the remaining weight while the chain enters again at q with the rest.
  void refraction(int np) {
    Chain c = startChain(np);
    for (int level = 1; !c.active.empty(); ++level) {
      passThrough(c);
      chainLevel(c, m_.transparency, level < s_.refractionDepth);
    }
    for (int i = 0; i < np; ++i) refracted_[i] = c.acc[i];
  }

  // One pass through the solid for each active path i of the chain (entering at from[i]
  // along fromD[i], facing normal fromNf[i]): paths that end inside it (no exit in the box,
  // total internal reflection) add their environment colour to acc; the rays that leave go
  // to rays_.
  void passThrough(Chain& c) {
    rays_.clear();
    const std::vector<Vec3>&from = c.from, &fromD = c.fromD, &fromNf = c.fromNf;
    auto end = [&](int i, Vec3 dir) { c.acc[i] += environment(dir) * c.weight[i]; };
    // the entering rays, clipped to the box
    std::vector<int> who;
    std::vector<Vec3> inO, inD;
    std::vector<float> inA, inB;
    for (int i : c.active) {
      const Vec3 t1 = refractDir(fromD[i], fromNf[i], 1.0f / m_.ior);
      if (glm::dot(t1, t1) == 0.0f) {  // only when ior < 1
        end(i, reflectDir(fromD[i], fromNf[i]));
        continue;
      }
      const Vec3 o = from[i] - fromNf[i] * eps_;
      float ta, tb;
      if (!clipToBox(o, t1, s_.boxMin, s_.boxMax, ta, tb)) {
        end(i, t1);
        continue;
      }
      who.push_back(i), inO.push_back(o), inD.push_back(t1), inA.push_back(ta), inB.push_back(tb);
    }
    // the exits: fast approx finds the brackets 16 rays per call and refines them together
    // (batched Newton); the other methods go to RaySearch::findMany
    std::vector<int> exitOwner;
    std::vector<Vec3> exitO, exitD;
    const bool batchExit =
        w_.search->method() == Method::Approx && !w_.search->reference() && w_.kernel->canDefer();
    if (batchExit) {
      exitBrackets(inO, inD, inA, inB);
      std::vector<float> ea, efa, eb, efb;
      for (size_t r = 0; r < who.size(); ++r) {
        if (!exitHit_[r]) {
          end(who[r], inD[r]);
          continue;
        }
        const auto& br = exitBracket_[r];
        exitOwner.push_back(who[r]), exitO.push_back(inO[r]), exitD.push_back(inD[r]);
        ea.push_back(br[0]), efa.push_back(br[1]), eb.push_back(br[2]), efb.push_back(br[3]);
      }
      const int ne = static_cast<int>(exitOwner.size());
      std::vector<float> te(ne);
      if (ne > 0)
        w_.search->refineMany(ne, exitO.data(), exitD.data(), ea.data(), efa.data(), eb.data(),
                              efb.data(), true, te.data());
      for (int e = 0; e < ne; ++e) exitO[e] += exitD[e] * te[e];
    } else {
      const int nw = static_cast<int>(who.size());
      std::vector<float> ox(nw), oy(nw), oz(nw), dx(nw), dy(nw), dz(nw), te(nw);
      std::vector<int> steps(nw);
      auto hit = std::make_unique<bool[]>(std::max(nw, 1));
      for (int r = 0; r < nw; ++r) {
        ox[r] = inO[r][0], oy[r] = inO[r][1], oz[r] = inO[r][2];
        dx[r] = inD[r][0], dy[r] = inD[r][1], dz[r] = inD[r][2];
      }
      w_.search->findMany(nw, ox.data(), oy.data(), oz.data(), dx.data(), dy.data(), dz.data(),
                          inA.data(), inB.data(), true, hit.get(), te.data(), steps.data());
      for (int r = 0; r < nw; ++r) {
        if (!hit[r]) {
          end(who[r], inD[r]);
          continue;
        }
        exitOwner.push_back(who[r]);
        exitO.push_back(inO[r] + inD[r] * te[r]), exitD.push_back(inD[r]);
      }
    }
    // the exit normals, and the rays that leave
    const int ne = static_cast<int>(exitOwner.size());
    std::vector<float> px(ne), py(ne), pz(ne), dx(ne), dy(ne), dz(ne), nx(ne), ny(ne), nz(ne);
    for (int e = 0; e < ne; ++e) {
      px[e] = exitO[e][0], py[e] = exitO[e][1], pz[e] = exitO[e][2];
      dx[e] = exitD[e][0], dy[e] = exitD[e][1], dz[e] = exitD[e][2];
    }
    if (ne > 0)
      w_.search->normals(ne, px.data(), py.data(), pz.data(), dx.data(), dy.data(), dz.data(),
                         nx.data(), ny.data(), nz.data());
    for (int e = 0; e < ne; ++e) {
      const int i = exitOwner[e];
      const Vec3 n2{nx[e], ny[e], nz[e]};
      const Vec3 inward = -n2;
      const Vec3 t2 = refractDir(exitD[e], inward, m_.ior);
      if (glm::dot(t2, t2) == 0.0f) {  // total internal reflection
        end(i, reflectDir(exitD[e], inward));
        continue;
      }
      rays_.add(exitO[e] + n2 * eps_, safeNormalize(t2), 0.0f, INFINITY, i);
    }
  }

  const SecondaryWorker& w_;
  const SecondaryJob& job_;
  const Scene& s_;
  const Material& m_;
  const float eps_;
  std::vector<int> rowX_, rowY_;
  std::vector<float> rowDx_, rowDy_, rowDz_;
  std::vector<size_t> pix_;
  std::vector<Vec3> p_, n_, d_, nf_, base_, local_, reflected_, refracted_;
  std::vector<char> shadowed_;
  RaySet rays_;
  std::vector<PendingEntry> pending_;
  std::vector<float> xs_, ys_, zs_, rs_, gs_, bs_;
  std::vector<std::array<float, 2 * kMaxSpans>> spans_;  // entry spans by ray id
  std::vector<int> nSpans_;
  std::vector<char> exitHit_;
  std::vector<std::array<float, 4>> exitBracket_;
  std::vector<float> eox_, eoy_, eoz_, edx_, edy_, edz_, ea_, efa_, eb_, efb_, et_, enx_, eny_,
      enz_;
};

}  // namespace

bool wantsSecondaryRays(const Scene& s) {
  const Material& m = s.material;
  return s.shadows || (s.reflectionDepth >= 1 && (m.reflectivity > 0 || m.transparency > 0)) ||
         (s.refractionDepth >= 1 && m.transparency > 0);
}

void shadeSecondary(const std::vector<SecondaryWorker>& workers, const SecondaryJob& job) {
  // Work items of kRows rows on the full image's grid, clipped to the window.
  const PixelWindow& win = job.window;
  const int first = win.y - win.y % kRows, end = win.y + win.height;
  const int items = (end - first + kRows - 1) / kRows;
  std::atomic<int> next{0};
  std::mutex errorMutex;
  std::exception_ptr error;
  auto worker = [&](const SecondaryWorker* sw) {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    try {
      BlockShader shader(*sw, job);
      for (int it = next.fetch_add(1); it < items; it = next.fetch_add(1))
        shader.shadeRows(std::max(win.y, first + it * kRows),
                         std::min(end, first + (it + 1) * kRows));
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

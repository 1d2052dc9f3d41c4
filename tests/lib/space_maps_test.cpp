// Space mappings mutate their array argument in place and return 1: each mapped
// coordinate is read back from the array's slot after the call.
#include "lib_harness.h"

namespace hfc::test {
namespace {

using V = std::vector<double>;

// Calls name(x-array, arrays..., reals...) and returns (value, x[1..3] after the call).
V mapped(const std::string& name, const std::vector<V>& arrays, const V& reals, const V& p) {
  V out;
  double value = 0;
  for (int i = 0; i < 3; ++i) {
    LibCall k;
    k.x();
    for (const V& a : arrays) k.array(a);
    for (double r : reals) k.real(r);
    Program& prog = k.build(name);
    value = valueAt(prog, p);
    k.resultSlot(k.xs + i);
    out.push_back(valueAt(k.p, p));
  }
  out.insert(out.begin(), value);
  return out;
}

void expectMapped(const V& got, const V& want) {
  EXPECT_EQ(got[0], 1.0);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(near(got[i + 1], want[i])) << "coordinate " << i + 1;
}

TEST(LibSpaceMaps, AffineMaps) {
  Rng r;
  for (int it = 0; it < 100; ++it) {
    V p = r.vec(3, -5, 5), d = r.vec(3, 0.5, 3), c = r.vec(3, -2, 2);
    double th = r.uni(-3, 3), C = std::cos(th), S = std::sin(th);
    expectMapped(mapped("hfshift3d", {}, d, p), {p[0] - d[0], p[1] - d[1], p[2] - d[2]});
    expectMapped(mapped("hfscale3d", {}, d, p), {p[0] / d[0], p[1] / d[1], p[2] / d[2]});
    expectMapped(mapped("hfrotate3dx", {}, {th}, p),
                 {p[0], p[1] * C + p[2] * S, -p[1] * S + p[2] * C});
    expectMapped(mapped("hfrotate3dy", {}, {th}, p),
                 {-p[2] * S + p[0] * C, p[1], p[2] * C + p[0] * S});
    expectMapped(mapped("hfrotate3dz", {}, {th}, p),
                 {p[0] * C + p[1] * S, -p[0] * S + p[1] * C, p[2]});
    expectMapped(
        mapped("hfstretch3d", {c}, d, p),
        {c[0] + (p[0] - c[0]) / d[0], c[1] + (p[1] - c[1]) / d[1], c[2] + (p[2] - c[2]) / d[2]});
  }
}

TEST(LibSpaceMaps, TwistAndTaper) {
  Rng r;
  for (int it = 0; it < 100; ++it) {
    V p = r.vec(3, -5, 5);
    double a1 = r.uni(-3, 0), a2 = r.uni(0.5, 3), t1 = r.uni(-2, 2), t2 = r.uni(-2, 2);
    double s1 = r.uni(0.3, 2), s2 = r.uni(0.3, 2);
    for (int axis = 0; axis < 3; ++axis) {
      const char* tw[] = {"hftwistx", "hftwisty", "hftwistz"};
      const char* tp[] = {"hftaperx", "hftapery", "hftaperz"};
      double t = (p[axis] - a1) / (a2 - a1), th = (1 - t) * t1 + t * t2;
      int u = (axis + 1) % 3, v = (axis + 2) % 3;
      V want = p;
      want[u] = p[u] * std::cos(th) + p[v] * std::sin(th);
      want[v] = -p[u] * std::sin(th) + p[v] * std::cos(th);
      expectMapped(mapped(tw[axis], {}, {a1, a2, t1, t2}, p), want);
      double scale = p[axis] < a1 ? s1 : p[axis] > a2 ? s2 : (1 - t) * s1 + t * s2;
      if (std::fabs(scale) < 1e-6) scale = 1;
      want = p;
      want[u] = p[u] / scale;
      want[v] = p[v] / scale;
      expectMapped(mapped(tp[axis], {}, {a1, a2, s1, s2}, p), want);
    }
  }
}

V spaceMapRef(V xt, const V& src, const V& dst, const V& b, bool cubic) {
  for (size_t i = 0; i + 2 < src.size(); i += 3) {
    double dt[3], q2 = 0;
    for (int j = 0; j < 3; ++j) {
      dt[j] = dst[i + j] - src[i + j];
      double q = (xt[j] - dst[i + j]) / (b[i + j] * (1 + std::fabs(dt[j])));
      q2 += q * q;
    }
    double w;
    if (cubic) {
      double rr = std::sqrt(q2);
      if (rr > 1) continue;
      w = (1 - rr) * (1 - rr) * (1 - rr) / (1 + rr);
    } else {
      w = std::exp(-q2);
    }
    for (int j = 0; j < 3; ++j) xt[j] -= w * dt[j];
  }
  return xt;
}

TEST(LibSpaceMaps, CubicAndExp) {
  Rng r;
  for (int it = 0; it < 100; ++it) {
    V src = r.vec(6, -2, 2), dst = r.vec(6, -2, 2), b = r.vec(6, 1, 3), p = r.vec(3, -3, 3);
    expectMapped(mapped("hfspacemapcubic", {src, dst, b}, {}, p),
                 spaceMapRef(p, src, dst, b, true));
    expectMapped(mapped("hfspacemapexp", {src, dst, b}, {}, p), spaceMapRef(p, src, dst, b, false));
  }
}

}  // namespace
}  // namespace hfc::test

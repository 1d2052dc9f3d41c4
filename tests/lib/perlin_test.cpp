// Perlin noise with frep's fixed tables: a transcription of the documented algorithm
// (perlin.cpp), zero at lattice points, bounded, continuous, deterministic; turbulence is
// its documented octave sum; both announce the deviation with a warning.
#include "lib_harness.h"

namespace hfc::test {
namespace {

using V = std::vector<double>;

double perm(double k) { return std::fmod((34 * k + 1) * k, 289.0); }
double grad(double h, double x, double y, double z) {
  int hh = static_cast<int>(std::fmod(h, 16.0));
  double u = hh < 8 ? x : y;
  double v = hh < 4 ? y : (hh == 12 || hh == 14) ? x : z;
  return ((hh & 1) ? -u : u) / std::sqrt(2.0) + ((hh & 2) ? -v : v) / std::sqrt(2.0);
}
double noise(const V& p) {
  double i0[3], r0[3], s[3];
  for (int a = 0; a < 3; ++a) {
    double fl = std::floor(p[a]);
    r0[a] = p[a] - fl;
    i0[a] = std::fmod(fl, 289.0);
    if (i0[a] < 0) i0[a] += 289;
    s[a] = r0[a] * r0[a] * (3 - 2 * r0[a]);
  }
  auto lerp = [](double t, double a, double b) { return a + t * (b - a); };
  double c[2][2][2];
  for (int dx = 0; dx < 2; ++dx)
    for (int dy = 0; dy < 2; ++dy)
      for (int dz = 0; dz < 2; ++dz) {
        double h = perm(perm(perm(i0[0] + dx) + i0[1] + dy) + i0[2] + dz);
        c[dx][dy][dz] = grad(h, r0[0] - dx, r0[1] - dy, r0[2] - dz);
      }
  double pl[2];
  for (int dz = 0; dz < 2; ++dz)
    pl[dz] = lerp(s[1], lerp(s[0], c[0][0][dz], c[1][0][dz]), lerp(s[0], c[0][1][dz], c[1][1][dz]));
  return lerp(s[2], pl[0], pl[1]);
}

double noiseP(const V& p, LibContext* ctx = nullptr) {
  LibCall k;
  k.x();
  double v = valueAt(k.build("hfa_noisep"), p);
  if (ctx) *ctx = k.ctx;
  return v;
}

TEST(LibPerlin, FixedTablesNoise) {
  LibContext ctx;
  noiseP({0.5, 0.5, 0.5}, &ctx);
  ASSERT_EQ(ctx.warnings.size(), 1u);
  EXPECT_NE(ctx.warnings[0].find("srand"), std::string::npos);
  Rng r;
  double maxAbs = 0;
  for (int it = 0; it < 400; ++it) {
    V p = r.vec(3, -20, 20);
    double n = noiseP(p);
    EXPECT_TRUE(near(n, noise(p), 1e-12));
    maxAbs = std::max(maxAbs, std::fabs(n));
    EXPECT_LE(std::fabs(n), 1.5);
    V q = {p[0] + 1e-5, p[1], p[2]};
    EXPECT_LT(std::fabs(noiseP(q) - n), 1e-4);
  }
  EXPECT_GT(maxAbs, 0.2);               // not a constant
  EXPECT_EQ(noiseP({3, -7, 12}), 0.0);  // gradient noise vanishes on the lattice
}

TEST(LibPerlin, Turbulence) {
  Rng r;
  for (int it = 0; it < 50; ++it) {
    V p = r.vec(3, -5, 5);
    double freq = r.uni(0.5, 20);
    LibCall k;
    k.x().real(freq);
    double got = valueAt(k.build("hfa_turbulence"), p);
    EXPECT_EQ(k.ctx.warnings.size(), 1u);
    double want = 0;
    for (double f = freq; f >= 1.0; f /= 2)
      want += std::fabs(2 * noise({p[0] * f, p[1] * f, p[2] * f}) - 1) / f;
    EXPECT_TRUE(near(got, want, 1e-12));
  }
}

}  // namespace
}  // namespace hfc::test

// The analytic packet routine (hfc::AnalyticPacket) against the scalar one it replaces
// (analyticIntersect<float>): the same hit, t and root count, bit for bit, for every lane,
// on every instruction-set variant this processor has, on the real models that qualify
// (quadric CSG, quadrics, the torus's quartic), entering and leaving, for rays from outside
// and from inside the box, in packets of 1 to 16 rays, empty ranges and axis-parallel rays
// included.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "hfc/compile.h"
#include "hfc/methods/analytic.h"
#include "hfc/methods/analytic_packet.h"

namespace {

class AnalyticPacketModels : public ::testing::TestWithParam<const char*> {};

TEST_P(AnalyticPacketModels, PacketGivesTheScalarRoutinesHits) {
  const std::string file = std::string(FREP_ASSETS_DIR) + "/models/" + GetParam();
  auto compiled = hfc::compileFile(file);
  ASSERT_TRUE(compiled.ok) << file;
  auto rec = hfc::recogniseAnalytic(compiled.program, {});
  ASSERT_TRUE(rec.model) << rec.reason;
  const hfc::AnalyticModel& model = *rec.model;
  const float box = 10.0f;
  int variants = 0;
  long hits[2] = {0, 0}, rays = 0;
  for (const char* isa : {"avx512", "avx2", "generic"}) {
    setenv("FREP_ANALYTIC_ISA", isa, 1);
    hfc::AnalyticPacket packet(model);
    if (std::strcmp(packet.isa(), isa) != 0) continue;  // not on this processor
    ++variants;
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int p = 0; p < 400; ++p) {
      const int n = 1 + p % 16;
      const bool seekExit = p % 2 == 1;
      float ox[16], oy[16], oz[16], dx[16], dy[16], dz[16], t0[16], t1[16];
      for (int i = 0; i < n; ++i) {
        // origins in the box or up to twice its size away, aimed near its centre or anywhere
        float o[3], d[3], len = 0;
        const float reach = p % 3 == 0 ? 1.0f : 2.0f;
        for (int a = 0; a < 3; ++a) o[a] = (2 * u(rng) - 1) * box * reach;
        for (int a = 0; a < 3; ++a) {
          const float aim = (2 * u(rng) - 1) * (p % 4 == 0 ? box : 0.3f * box);
          d[a] = aim - o[a], len += d[a] * d[a];
        }
        if (i % 5 == 4) d[i % 3] = 0, len = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        len = std::sqrt(len);
        ox[i] = o[0], oy[i] = o[1], oz[i] = o[2];
        dx[i] = d[0] / len, dy[i] = d[1] / len, dz[i] = d[2] / len;
        t0[i] = u(rng) * 3.0f, t1[i] = t0[i] + u(rng) * 4.0f * box;
        if (i == 9) t1[i] = t0[i];  // an empty range
      }
      const hfc::AnalyticPacket::Rays rs{n, ox, oy, oz, dx, dy, dz, t0, t1};
      bool hit[16];
      float t[16];
      int roots[16];
      packet.intersect(rs, seekExit, hit, t, roots);
      for (int i = 0; i < n; ++i) {
        const float o[3] = {ox[i], oy[i], oz[i]}, d[3] = {dx[i], dy[i], dz[i]};
        const hfc::AnalyticHit want =
            hfc::analyticIntersect<float>(model, o, d, t0[i], t1[i], seekExit);
        ++rays, hits[seekExit] += want.hit;
        ASSERT_EQ(hit[i], want.hit) << isa << " packet " << p << " lane " << i;
        ASSERT_EQ(roots[i], want.roots) << isa << " packet " << p << " lane " << i;
        if (want.hit) {
          ASSERT_EQ(t[i], static_cast<float>(want.t)) << isa << " packet " << p << " lane " << i;
        }
      }
    }
  }
  unsetenv("FREP_ANALYTIC_ISA");
  EXPECT_GE(variants, 2);  // the generic loops and at least one vector variant
  // the rays exercise both outcomes in both directions
  EXPECT_GT(hits[0], rays / 20);
  EXPECT_GT(hits[1], rays / 20);
}

INSTANTIATE_TEST_SUITE_P(Models, AnalyticPacketModels,
                         ::testing::Values("cup.hf", "sphere.hf", "ellipsoid.hf", "torus.hf",
                                           "tests/glass_slab.hf", "tests/thin_shell.hf"),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

}  // namespace

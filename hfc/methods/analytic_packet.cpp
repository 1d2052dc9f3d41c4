// AnalyticPacket: the flattened model, the variant for this processor, the lanes' set-up and
// the scalar fallbacks (solvePolynomial for degree 3-4 leaves, analyticIntersect for trees
// too large for the lanes' fixed arrays).
#include "hfc/methods/analytic_packet.h"

#include "hfc/batch/simd_variant.h"
#include "hfc/methods/analytic_packet_lanes.h"
#include "hfc/methods/solvers.h"

namespace hfc {

namespace analytic_packet {
void intersectGeneric(const Model& m, Lanes& lanes, bool seekExit) {
  intersectLanes(m, lanes, seekExit);
}
}  // namespace analytic_packet

namespace {
int solveScalar(const float* q, int deg, float* roots) {
  return solve::solvePolynomial<float>(q, deg, roots);
}
}  // namespace

AnalyticPacket::AnalyticPacket(const AnalyticModel& model) : model_(model) {
  const SimdLevel level = chooseSimdLevel("FREP_ANALYTIC_ISA");
  fn_ = level == SimdLevel::Avx512 ? analytic_packet::intersectAvx512
        : level == SimdLevel::Avx2 ? analytic_packet::intersectAvx2
                                   : analytic_packet::intersectGeneric;
  isa_ = simdLevelName(level);
  const size_t L = model.leaves.size();
  packed_ = L <= static_cast<size_t>(analytic_packet::kMaxLeaves) && model.sparse.size() == L;
  if (!packed_) return;
  termBegin_.push_back(0);
  for (size_t i = 0; i < L; ++i) {
    degree_.push_back(model.leaves[i].degree);
    for (const SparseTerm& s : model.sparse[i])
      terms_.push_back({static_cast<float>(s.c), s.e[0], s.e[1], s.e[2]});
    termBegin_.push_back(static_cast<int>(terms_.size()));
  }
  for (const CsgNode& n : model.postfix) {
    op_.push_back(static_cast<int>(n.op));
    leafOf_.push_back(n.leaf);
  }
}

AnalyticPacket::~AnalyticPacket() = default;

void AnalyticPacket::intersect(const Rays& rays, bool seekExit, bool* hit, float* t,
                               int* roots) const {
  if (!packed_) {
    for (int i = 0; i < rays.n; ++i) {
      const float o[3] = {rays.ox[i], rays.oy[i], rays.oz[i]};
      const float d[3] = {rays.dx[i], rays.dy[i], rays.dz[i]};
      const AnalyticHit h =
          analyticIntersect<float>(model_, o, d, rays.t0[i], rays.t1[i], seekExit);
      hit[i] = h.hit, t[i] = static_cast<float>(h.t), roots[i] = h.roots;
    }
    return;
  }
  analytic_packet::Model m;
  m.leaves = static_cast<int>(degree_.size());
  m.maxDegree = model_.maxDegree;
  m.postfixLen = static_cast<int>(op_.size());
  m.degree = degree_.data(), m.termBegin = termBegin_.data(), m.terms = terms_.data();
  m.op = op_.data(), m.leafOf = leafOf_.data();
  m.solveScalar = solveScalar;
  double c[3];
  rayCentre(model_, c);
  for (int a = 0; a < 3; ++a) m.centre[a] = static_cast<float>(c[a]);
  analytic_packet::Lanes L;
  for (int j = 0; j < kLanes; ++j) {
    const int s = j < rays.n ? j : 0;  // spare lanes repeat ray 0
    L.ox[j] = rays.ox[s], L.oy[j] = rays.oy[s], L.oz[j] = rays.oz[s];
    L.dx[j] = rays.dx[s], L.dy[j] = rays.dy[s], L.dz[j] = rays.dz[s];
    L.t0[j] = rays.t0[s], L.t1[j] = rays.t1[s];
  }
  fn_(m, L, seekExit);
  for (int j = 0; j < rays.n; ++j) hit[j] = L.hit[j] != 0, t[j] = L.t[j], roots[j] = L.roots[j];
}

}  // namespace hfc

// The analytic method's ray routine, analyticIntersect<float>, for packets of up to 16 rays:
// the leaves are restricted to all the rays and their quadratics solved in vector
// instructions, then the segments between roots are classified for all the lanes at once
// (analytic_packet_lanes.h). Each lane's hit, t and root count are the scalar routine's,
// bit for bit (a test checks it on every variant this processor has). The variant is the
// widest the processor has; FREP_ANALYTIC_ISA=avx512|avx2|generic asks for one (tests).
// Degree 3 and 4 leaves are solved lane by lane; trees of more than 64 leaves take the
// scalar routine for every lane.
#pragma once

#include <vector>

#include "hfc/methods/analytic.h"

namespace hfc {

namespace analytic_packet {
struct Model;
struct Lanes;
struct Term;
}  // namespace analytic_packet

class AnalyticPacket {
 public:
  static constexpr int kLanes = 16;

  // The model must outlive the packet routine (it keeps a flattened copy and a reference).
  explicit AnalyticPacket(const AnalyticModel& model);
  ~AnalyticPacket();
  AnalyticPacket(const AnalyticPacket&) = delete;
  AnalyticPacket& operator=(const AnalyticPacket&) = delete;

  struct Rays {
    int n = 0;  // at most kLanes
    const float *ox, *oy, *oz, *dx, *dy, *dz, *t0, *t1;
  };
  // For each ray i: analyticIntersect<float>(model, o_i, d_i, t0_i, t1_i, seekExit) as
  // hit[i], t[i] (where hit) and roots[i].
  void intersect(const Rays& rays, bool seekExit, bool* hit, float* t, int* roots) const;
  const char* isa() const { return isa_; }

  using IntersectFn = void (*)(const analytic_packet::Model&, analytic_packet::Lanes&, bool);

 private:
  const AnalyticModel& model_;
  bool packed_ = false;  // false: the scalar routine per lane
  std::vector<int> degree_, termBegin_, op_, leafOf_;
  std::vector<analytic_packet::Term> terms_;
  IntersectFn fn_;
  const char* isa_;
};

}  // namespace hfc

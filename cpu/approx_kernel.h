// The approximate method of docs/ray_methods.md on the float batch evaluator: uniform sign
// search, then safeguarded Newton. For throughput every evaluator call covers all active
// lanes times several sign-search steps; the result is the same as stepping one at a time.
#pragma once

#include <memory>
#include <vector>

#include "cpu/ray_batch.h"
#include "hfc/batch/batch_evaluator.h"
#include "hfc/ir/ir.h"
#include "hfc/methods/cell_tape_evaluator.h"
#include "hfc/methods/double_resample.h"
#include "hfc/methods/sign_grid.h"
#include "hfc/methods/span_cull.h"

namespace frep::cpu {

class ApproxKernel : public SurfaceKernel {
 public:
  ApproxKernel(const hfc::Program& program);
  void prepare(const MethodParams& method, const std::vector<double>& params) override;
  void intersect(RayBatch& rays) override;
  void colors(const float* xs, const float* ys, const float* zs, float* r, float* g, float* b,
              int n) override;
  bool canDefer() const override { return true; }
  void refineEntries(EntrySet& entries) override;
  // Empty-space skipping for the sign search of batches that come without spans (nullptr:
  // every sample is evaluated): the grid's own walk. The grid must outlive the intersect
  // calls; the hits are the same either way.
  void setSignGrid(const hfc::SignGrid* grid) { grid_ = grid; }
  // Tape pruning per cell (nullptr: the full tape everywhere): the sign search runs each
  // point's cell tape with every choice (`search`: same signs), the Newton refinement and the
  // gradient normals its tape of exact choices only (`refine`: same values); central
  // differences and colours the full one. The tapes must outlive the intersect calls.
  void setCellTapes(const hfc::CellTapes* search, const hfc::CellTapes* refine);
  // docs/ray_methods.md, "Float overflow": samples with no finite float value take the sign
  // of their double value (hfc::DoubleResampler); on for models that can leave float's range
  // over the frame's box (hfc::mayLeaveFloatRange), as the GPU's HF_DOUBLE_VALUE.
  void setDoubleResample(bool on) { resample_ = on; }
  // docs/ray_methods.md, "Span culling": runs of samples an interval enclosure proves on the
  // searched side are not evaluated (hfc::cullRanges); on where hfc::spanCullPays, as the
  // GPU's HF_SPAN_CULL. The hits are the same either way.
  void setSpanCull(bool on) { cull_ = on; }

 private:
  struct Lane;  // per-ray search state
  void signSearch(RayBatch& rays, Lane* lanes);
  void refine(RayBatch& rays, Lane* lanes);
  void refineSlice(EntrySet& e, int base, int n);
  void centralNormals(EntrySet& e, int base, int n);
  void refineBracketValues(const float* ox, const float* oy, const float* oz, const float* dx,
                           const float* dy, const float* dz, const float* a, float* fa,
                           const float* b, float* fb, int n);
  void eval(int n);      // f at px_/py_/pz_ into f_
  void evalGrad(int n);  // f and gradient
  void noteLoopCap();

  MethodParams method_;
  const hfc::SignGrid* grid_ = nullptr;
  int aDim_, sDim_;
  bool hasLoops_ = false;  // the model has while loops: samples may stop at the loop cap
  hfc::BatchEvaluator eval_;
  int fullOps_ = 0;  // ops per point of the full tape (the stats without pruning)
  std::vector<float> params_;
  std::vector<double> paramsDouble_;  // the same for the interval enclosures of span culling
  hfc::IntervalEvaluator interval_;   // the enclosures of span culling
  bool cull_ = false;
  const hfc::CellTapes *cellTapes_ = nullptr, *refineTapes_ = nullptr;
  std::unique_ptr<hfc::CellTapeEvaluator> cells_, refineCells_;
  std::vector<float> px_, py_, pz_, f_, gx_, gy_, gz_;
  std::vector<float> attrs_;
  std::vector<int> iters_, live_;  // refinement state per entry
  std::vector<float> g_, egx_, egy_, egz_;
  std::vector<float*> attrPtrs_;  // attrs_ rows, one per s[k]
  hfc::DoubleResampler resampler_;
  bool resample_ = false;
  std::vector<uint8_t> bisect_;  // per refined entry: an end's value came from double
};

}  // namespace frep::cpu

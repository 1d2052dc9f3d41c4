// Whether a model can leave float's range over a box (docs/ray_methods.md, "Float overflow"):
// the double enclosure of some value it computes there reaches past half of FLT_MAX, or an
// R-function's operands are large enough that their squares overflow float. Only such a model
// can have a float sample that is not finite where its double value is, so only such a model
// needs the double re-evaluation of its non-finite samples (the GPU's hf_value_d, the CPU's
// double point values); for any other, a non-finite float sample is a domain error, which
// double would not change. Sound: true whenever some point of the box overflows float.
#pragma once

#include <span>

#include "hfc/eval/evaluators.h"
#include "hfc/ir/ir.h"

namespace hfc {

bool mayLeaveFloatRange(const Program& p, const Interval box[3], std::span<const double> params);
// The same over a scene's box [lo, hi], widened by 1e-2 a side for the samples of central
// differences just outside it; params padded with zeros to the model's aDim.
bool mayLeaveFloatRange(const Program& p, const float lo[3], const float hi[3],
                        std::span<const double> params);
// The same within a relative 1e-6 of one point (each axis widened by 1e-6 x max(1, |x|)):
// whether a float evaluation there may overflow where the double one does not.
bool mayLeaveFloatRangeNear(const Program& p, std::span<const double> point,
                            std::span<const double> params);

}  // namespace hfc

// Span culling for the sign search (docs/ray_methods.md, "Span culling"): runs of samples
// along a ray whose segment f's interval enclosure proves to be on the side the search is
// stepping through are not evaluated. The sign grid does the same per cell; this does it per
// ray segment, so a long ray through one undecided cell (a camera inside a huge box) does
// not evaluate every sample. The search keeps its sample positions t_k = min(t0 + k step, t1)
// and its first bracket; each culled run's last sample is still evaluated, as the near end a
// bracket after it needs. The GPU's root_approx.glsl (HF_SPAN_CULL) grows and shrinks its
// runs by the same rule.
#pragma once

#include <span>

#include "hfc/eval/evaluators.h"
#include "hfc/ir/ir.h"

namespace hfc {

constexpr int kSpanCullFirstRun = 32;      // samples in the first run tried, and the smallest
constexpr int kSpanCullLongestRun = 4096;  // a proven run doubles the next one, up to this
// A segment's box is widened by this share of its coordinates' magnitude: a few units in the
// last place of float, the rounding of the sample points o + t d.
constexpr double kSpanCullPad = 4.0 * 1.1920928955078125e-7;
// Culling pays where a ray can take this many samples: fewer, and the enclosures cost about
// what the samples they save do.
constexpr int kSpanCullMinSamples = 2048;

// Whether a scene's search culls spans: its box's diagonal takes at least kSpanCullMinSamples
// steps, maxSteps allows as many, and the model has no while loop (an enclosure of a loop
// runs it until its test is decided or the cap is reached, and mostly proves nothing). The
// rule of both backends.
bool spanCullPays(const Program& program, const float lo[3], const float hi[3], float step,
                  int maxSteps);

// Whether f's enclosure proves every point of the segment o + t d, t in [ta, tb], on the
// outside (seekExit: the inside) with the sign grid's margin (classifyEnclosure); the box is
// widened by the rounding of the float sample points.
bool segmentProven(const IntervalEvaluator& f, std::span<const double> params, const float o[3],
                   const float d[3], float ta, float tb, bool seekExit);

// The sample ranges ([first, last] index pairs in increasing order, nRanges of them, into
// ranges) with the runs that segmentProven clears taken out: each range is tried in runs of
// kSpanCullFirstRun samples, a proven run doubling the next and an unproven one halving it
// down to the first length, past which those samples stay. Returns the new count (at most
// maxRanges, the last widened to fit); ranges must hold 2 maxRanges ints.
int cullRanges(const IntervalEvaluator& f, std::span<const double> params, const float o[3],
               const float d[3], float t0, float t1, float step, bool seekExit, int* ranges,
               int nRanges, int maxRanges);

}  // namespace hfc

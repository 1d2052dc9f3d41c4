// The GPU's pruned approximate search (docs/ray_methods.md, "Tape pruning per cell", GPU):
// whether a frame uses it, the sign grid and prune mask it reads (built on the CPU, kept
// while the box, parameters and grid resolution stay the same), and the primary chain whose
// first_hit pass runs root_approx_guarded.glsl.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gpu/passes/mask_texture.h"
#include "gpu/passes/pass_chain.h"
#include "hfc/ir/ir.h"
#include "hfc/methods/prune_mask.h"
#include "hfc/methods/sign_grid.h"
#include "render/scene.h"

namespace frep::gpu {

// The primary chain with the pruned search in first_hit; guardedValue: the model code holds
// hf_value_guarded (hfc::emitGuardedValue) and the search calls it.
PassChain guardedPrimaryChain(const hfc::GlslModel& model, bool guardedValue);

// Appends hf_value_guarded (hfc::emitGuardedValue) for these guards to the model code, for the
// passes that define HF_GUARDED_VALUE.
void appendGuardedValue(hfc::GlslModel& model, const hfc::Program& program,
                        const std::vector<int>& guards);

class PrunedSearch {
 public:
  // The guards (choice bits) a model's guarded shader gets; 0: the plain value in the pruned
  // search (only the skipping). requested >= 0: that many where the model allows guards.
  static int guardsFor(const hfc::Program& program, int requested = -1);

  // Whether this frame can take the pruned search: approx, method.prune on, a sign grid
  // (method.grid > 0), primary rays only, a model the grid can be built for.
  static bool applies(const Scene& scene, const hfc::Program& program, bool secondaryRays);

  // The mask for the scene (built on first use or when the box, parameters or resolution
  // changed; the texture re-uploaded then); nullptr when the grid could not be built.
  // maxGuards: choice bits to compute (0: skipping only).
  const hfc::PruneMask* prepare(const hfc::Program& program, const Scene& scene, int maxGuards);
  // Binds the mask texture to `unit` in every pass of the chain that reads it.
  void bind(PassChain& chain, int unit) const;
  const hfc::PruneMask& mask() const { return *mask_; }

 private:
  std::unique_ptr<hfc::SignGrid> grid_;
  std::unique_ptr<hfc::PruneMask> mask_;
  std::unique_ptr<MaskTexture> texture_;
  Vec3 boxMin_{}, boxMax_{};
  std::vector<double> params_;
  int res_ = 0, guards_ = -1;
};

}  // namespace frep::gpu

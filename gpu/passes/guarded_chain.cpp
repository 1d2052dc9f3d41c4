// The pruned search's chain and its mask (guarded_chain.h).
#include "gpu/passes/guarded_chain.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "hfc/glsl/guarded_value.h"

namespace frep::gpu {

PassChain guardedPrimaryChain(const hfc::GlslModel& model, bool guardedValue) {
  PassChain chain;
  PassSpec first{"first_hit", {}, {"hit", "normal"}, "", true, {}};
  setRootMethod(first, Method::Approx);
  first.aliases["root_method.glsl"] = "root_approx_guarded.glsl";
  if (guardedValue) first.defines += "#define HF_GUARDED_VALUE 1\n";
  chain.add(first, model);
  bool colour = modelSDim(model) >= 3;
  chain.add({"shade", {{"u_hitTex", "hit"}, {"u_normalTex", "normal"}}, {"color"}, "", colour, {}},
            model);
  return chain;
}

void appendGuardedValue(hfc::GlslModel& model, const hfc::Program& program,
                        const std::vector<int>& guards) {
  if (!model.code.empty() && model.code.back() != '\n') model.code += '\n';
  model.code += "#if defined(HF_GUARDED_VALUE)\n";
  model.code += hfc::emitGuardedValue(program, guards);
  model.code += "#endif\n";
  int lines = 0;
  for (char ch : model.code) lines += ch == '\n';
  model.lineMap.resize(lines, 0);
}

int PrunedSearch::guardsFor(const hfc::Program& program, int requested) {
  if (!hfc::guardedValueApplies(program)) return 0;
  if (requested >= 0) return requested;
  // FREP_GPU_GUARDS=N: a testing and measuring aid (N guards, at most 48)
  if (const char* e = std::getenv("FREP_GPU_GUARDS")) return std::atoi(e);
  return 0;
}

bool PrunedSearch::applies(const Scene& scene, const hfc::Program& program, bool secondaryRays) {
  (void)program;
  return !secondaryRays && scene.method.prune && scene.method.signGrid > 0;
}

const hfc::PruneMask* PrunedSearch::prepare(const hfc::Program& program, const Scene& scene,
                                            int maxGuards) {
  const int res = scene.method.signGrid;
  // The parameters the model never reads do not change the grid (an animation of one keeps it).
  std::vector<double> read = scene.params;
  for (size_t i = 0; i < read.size(); ++i)
    if (std::none_of(program.code.begin(), program.code.end(), [i](const hfc::Instr& in) {
          return in.op == hfc::Op::Param && in.ia == static_cast<int>(i);
        }))
      read[i] = 0.0;
  if (!grid_ || boxMin_ != scene.boxMin || boxMax_ != scene.boxMax || params_ != read ||
      res_ != res) {
    const double lo[3] = {scene.boxMin[0], scene.boxMin[1], scene.boxMin[2]};
    const double hi[3] = {scene.boxMax[0], scene.boxMax[1], scene.boxMax[2]};
    hfc::SignGridOptions opt;
    opt.resolution = res;
    grid_ =
        std::make_unique<hfc::SignGrid>(hfc::SignGrid::build(program, scene.params, lo, hi, opt));
    boxMin_ = scene.boxMin, boxMax_ = scene.boxMax, params_ = read, res_ = res;
    mask_.reset();
  }
  if (grid_->empty()) return nullptr;
  if (!mask_ || guards_ != maxGuards) {
    hfc::PruneMaskOptions opt;
    opt.maxGuards = maxGuards;
    mask_ =
        std::make_unique<hfc::PruneMask>(hfc::PruneMask::build(program, scene.params, *grid_, opt));
    guards_ = maxGuards;
    if (std::getenv("FREP_GPU_STATS")) {
      const hfc::SignGridStats& st = grid_->stats();
      std::fprintf(stderr,
                   "frep gpu: sign grid %dx%dx%d, %.1f%% outside, %.1f ms; prune mask: %ld of %ld "
                   "cells evaluated, %zu guards, %d distinct choices, %.1f of %d ops per point "
                   "(estimate), %.1f ms\n",
                   grid_->dims()[0], grid_->dims()[1], grid_->dims()[2],
                   st.cells ? 100.0 * st.outside / st.cells : 0.0, st.milliseconds,
                   mask_->evaluatedCells(), st.cells, mask_->guards().size(),
                   mask_->distinctChoices(), mask_->meanOps(), mask_->fullOps(),
                   mask_->milliseconds());
    }
    if (!texture_) texture_ = std::make_unique<MaskTexture>();
    texture_->upload(*mask_);
  }
  return mask_.get();
}

void PrunedSearch::bind(PassChain& chain, int unit) const {
  for (size_t i = 0; i < chain.size(); ++i) {
    const ShaderProgram& p = chain.pass(i).program();
    if (p.location("hf_maskTex") >= 0) texture_->bind(p, unit);
  }
}

}  // namespace frep::gpu

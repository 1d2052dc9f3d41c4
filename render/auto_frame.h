// Auto-framing (`camera = auto`): the model's extent, found as the bounding box of the cells
// of the scene box that interval arithmetic cannot prove outside (hfc's sign grid), refined
// by searching the extent again until it stops shrinking. The rays' box shrinks to the extent
// plus a margin (never past the scene box), and the auto camera (render/camera.h) frames that
// box, so a bare model fills the image and the root search does less work.
#pragma once

#include <span>
#include <string>

#include "hfc/ir/ir.h"
#include "render/scene.h"

namespace frep {

struct FramingOptions {
  int resolution = 32;            // cells along the searched box's long side, per pass
  int maxPasses = 4;              // searches of the box, each inside the previous extent
  double marginShare = 0.02;      // margin on each side: this share of the extent's long side
  double maxMilliseconds = 1500;  // budget of the whole search (a coarser extent past it)
};

struct Framing {
  bool found = false;               // some cell may hold the surface or the inside
  Vec3 extentMin{0}, extentMax{0};  // the cells not proven outside (when found)
  Vec3 boxMin{0}, boxMax{0};        // the rays' box: extent + margin, within the searched box
  Vec3 searchedMin{0}, searchedMax{0};
  int passes = 0;
  long evaluations = 0;  // interval evaluations of all passes
  double milliseconds = 0;
};

// Searches [lo, hi] for the model's extent with parameters `params` (a[1..]).
Framing findFraming(const hfc::Program& program, std::span<const double> params, Vec3 lo, Vec3 hi,
                    const FramingOptions& opt = {});

// The framing of the scene's box at its parameters.
Framing findFraming(const hfc::Program& program, const Scene& scene,
                    const FramingOptions& opt = {});

// Gives the scene the framed box (when something was found); the camera stays auto.
void applyFraming(Scene& scene, const Framing& framing);

// One line for the user: "framing: extent (x y z)..(x y z), box ..., N interval evaluations"
// or "framing: no surface found in the box ...; the whole box is framed".
std::string describeFraming(const Framing& framing);

}  // namespace frep

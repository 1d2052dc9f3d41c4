// Scene -> uniforms: the camera (frep::cameraFrame, computed once on the CPU), the box, the
// method parameters, the material, lights and background, and the model parameters a[] (hf_a).
// Every pass gets all of them; a pass that does not use one simply lacks the uniform.
#pragma once

#include "gpu/passes/shader_program.h"
#include "render/scene.h"

namespace frep::gpu {

void setSceneUniforms(const ShaderProgram& p, const Scene& scene);

}  // namespace frep::gpu

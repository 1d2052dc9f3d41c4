// GLFW window smoke test (run under xvfb-run by CTest): open a GL 4.5 core window, render the
// sphere through the pass chain with the window's context, clear and swap once.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>

#include "gpu/context/glfw_context.h"
#include "gpu/gl.h"
#include "gpu/gpu_renderer.h"
#include "tests/gpu/sphere_glsl.h"

int main() {
  try {
    frep::gpu::GlfwContext window(64, 64, "frep smoke", true);
    std::printf("glfw: %s | %s\n", window.glRenderer().c_str(), window.glVersion().c_str());
    frep::GpuOptions o;
    o.externalContext = &window;
    auto r = frep::makeGpuRendererFromGlsl(frep::gpu::test::sphereGlsl(), o);
    frep::Scene s;
    s.width = s.height = 32;
    s.params = {3.0};
    frep::RenderInfo info;
    frep::Frame f = r->render(s, info);
    double hits = 0;
    for (float h : f.hit) hits += h;
    window.makeCurrent();
    glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    window.swapBuffers();
    glfwPollEvents();
    std::printf("device=%s hits=%.0f\n", info.device.c_str(), hits);
    if (hits < 10) {
      std::fprintf(stderr, "too few hit pixels\n");
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glfw smoke: %s\n", e.what());
    return 1;
  }
}

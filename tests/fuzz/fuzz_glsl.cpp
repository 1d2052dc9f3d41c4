// libFuzzer: the GLSL emitter. Every model that compiles is emitted and the shader (the
// model's code behind #version 450, with a main that calls its value, gradient and interval
// forms) must pass glslangValidator, so emitter bugs show without a GPU.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "hfc/glsl/glsl_emitter.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto p = frep::fuzz::compileInput(data, size, true);
  if (!p) return 0;
  hfc::GlslModel m = hfc::emitGlsl(*p);
  static const std::string path = [] {
    char t[] = "/tmp/frep_fuzz_glsl.XXXXXX";
    return std::string(mkdtemp(t)) + "/model.frag";
  }();
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return 0;
  std::fputs("#version 450\n", f);
  std::fputs(m.code.c_str(), f);
  std::fputs(
      "\nlayout(location = 0) out vec4 o;\nvoid main() {\n  vec3 p = gl_FragCoord.xyz;\n"
      "  vec2 i = hf_interval(p, p + 1.0);\n"
      "  o = vec4(hf_value(p), hf_gradient(p).x, i.x, i.y);\n}\n",
      f);
  std::fclose(f);
  std::string cmd = "glslangValidator " + path + " > " + path + ".log 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    std::fprintf(stderr, "glslangValidator rejected the emitted GLSL (%s.log)\n", path.c_str());
    __builtin_trap();
  }
  return 0;
}

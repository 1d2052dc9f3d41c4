// The context paths behind gpu/context.h: each reports GL 4.5 and its renderer; bad names
// and impossible paths give clear errors.
#include <gtest/gtest.h>

#include "gpu/context.h"
#include "gpu/gl.h"

namespace frep::gpu {
namespace {

void expectWorking(const std::string& name) {
  std::unique_ptr<Context> c = createContext(parseContextKind(name));
  ASSERT_TRUE(c);
  EXPECT_FALSE(c->glRenderer().empty());
  EXPECT_NE(c->glRenderer(), "(null)");
  EXPECT_NE(c->glVersion().find("4."), std::string::npos) << c->glVersion();
  c->makeCurrent();
  GLint major = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  EXPECT_EQ(major, 4);
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
}

TEST(GpuContext, EglSurfaceless) { expectWorking("egl"); }
TEST(GpuContext, EglDevice) { expectWorking("egl-device"); }
TEST(GpuContext, OsmesaModule) { expectWorking("osmesa"); }
TEST(GpuContext, AutoPicksAHeadlessPath) {
  std::unique_ptr<Context> c = createContext(ContextKind::Auto);
  EXPECT_TRUE(c->kind() == "egl" || c->kind() == "egl-device" || c->kind() == "osmesa")
      << c->kind();
}

TEST(GpuContext, SwitchingBetweenContextsRebindsTheLoader) {
  auto a = createContext(ContextKind::Egl);
  auto b = createContext(ContextKind::Osmesa);
  for (Context* c : {a.get(), b.get(), a.get()}) {
    c->makeCurrent();
    const GLubyte* r = glGetString(GL_RENDERER);
    ASSERT_NE(r, nullptr) << c->kind();
  }
}

TEST(GpuContext, UnknownNameIsAClearError) {
  try {
    parseContextKind("vulkan");
    FAIL() << "no error";
  } catch (const ContextError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("vulkan"), std::string::npos);
    EXPECT_NE(m.find("egl-device"), std::string::npos);  // lists the choices
  }
}

}  // namespace
}  // namespace frep::gpu

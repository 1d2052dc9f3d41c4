// The panel's widgets, each writing straight into the session's scene.
#include "viewer/panel.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>

namespace frep::viewer {

namespace {

bool colour(const char* label, Vec3& c) { return ImGui::ColorEdit3(label, &c[0]); }

ParamRange rangeOf(const Scene& s, int k) {
  for (const ParamRange& r : s.paramRanges)
    if (r.index == k) return r;
  return ParamRange{k, -10, 10};
}

}  // namespace

Panel::Panel(gpu::GlfwContext& window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
  ImGui::StyleColorsDark();
  window.makeCurrent();
  ImGui_ImplGlfw_InitForOpenGL(window.window(), true);
  ImGui_ImplOpenGL3_Init("#version 450");
}

Panel::~Panel() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

bool Panel::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool Panel::wantsKeys() const { return ImGui::GetIO().WantCaptureKeyboard; }

void Panel::draw(ViewerSession& session) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  Scene& s = session.view();
  bool edited = false;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(320, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
  if (ImGui::Begin("frep view")) {
    const HudState& h = session.hud();
    ImGui::Text("%.2f ms  %.1f fps  scale %.3f", h.ms, h.ms > 0 ? 1000 / h.ms : 0.0, h.scale);
    if (h.gpuMs >= 0) ImGui::Text("GL timer %.2f ms", h.gpuMs);
    ImGui::TextWrapped("%s: %s", h.backend.c_str(), h.device.c_str());
    ImGui::TextWrapped("method %s%s%s%s", h.method.c_str(), h.methodReason.empty() ? "" : " (",
                       h.methodReason.c_str(), h.methodReason.empty() ? "" : ")");
    ImGui::Text("hit %.1f%%  loop cap %ld  overflows %ld", 100 * h.hitShare, h.loopCapHits,
                h.stackOverflows);
    const ImVec4 warn(1, 0.75f, 0.3f, 1);
    if (h.nonFinite)
      ImGui::TextColored(warn, "NaN/inf colour in %ld pixels (shown as 0)", h.nonFinite);
    if (h.envNonFinite)
      ImGui::TextWrapped("environment %s: %ld NaN/inf texels read as 0", h.envPath.c_str(),
                         h.envNonFinite);
    if (!h.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", h.error.c_str());

    if (ImGui::CollapsingHeader("Method", ImGuiTreeNodeFlags_DefaultOpen)) {
      const Method methods[] = {Method::Approx, Method::Analytic, Method::Interval, Method::Auto};
      int m = 0;
      for (int i = 0; i < 4; ++i)
        if (s.method.method == methods[i]) m = i;
      if (ImGui::Combo("method", &m, "approx\0analytic\0interval\0auto\0")) {
        s.method.method = methods[m];
        edited = true;
      }
      edited |= ImGui::DragFloat("step", &s.method.step, 0.001f, 1e-4f, 10, "%.4f");
      edited |= ImGui::DragFloat("tolerance", &s.method.tolerance, 1e-5f, 1e-7f, 1, "%.6f");
      edited |= ImGui::DragInt("max steps", &s.method.maxSteps, 16, 1, 1000000);
      edited |= ImGui::DragInt("interval stack", &s.method.intervalStack, 1, 1, 1024);
      edited |= ImGui::DragInt("sign grid", &s.method.signGrid, 1, 0, 1024);
      int n = s.method.normals == NormalMode::Gradient ? 0 : 1;
      if (ImGui::Combo("normals", &n, "gradient\0central\0")) {
        s.method.normals = n ? NormalMode::CentralDifference : NormalMode::Gradient;
        edited = true;
      }
    }
    if (ImGui::CollapsingHeader("Shading")) {
      edited |= ImGui::Checkbox("shadows", &s.shadows);
      edited |= ImGui::SliderInt("reflection depth", &s.reflectionDepth, 0, 16);
      edited |= ImGui::SliderInt("refraction depth", &s.refractionDepth, 0, 16);
      Material& mt = s.material;
      edited |= colour("colour", mt.color);
      edited |= ImGui::SliderFloat("ambient", &mt.ambient, 0, 1);
      edited |= ImGui::SliderFloat("diffuse", &mt.diffuse, 0, 1);
      edited |= ImGui::SliderFloat("specular", &mt.specular, 0, 1);
      edited |= ImGui::SliderFloat("shininess", &mt.shininess, 1, 256);
      edited |= ImGui::SliderFloat("reflectivity", &mt.reflectivity, 0, 1);
      edited |= ImGui::SliderFloat("transparency", &mt.transparency, 0, 1);
      edited |= ImGui::SliderFloat("ior", &mt.ior, 1, 3);
      if (!s.lights.empty()) edited |= ImGui::DragFloat3("light", &s.lights[0].position[0], 0.5f);
      edited |= colour("background", s.background);
      edited |= colour("background top", s.backgroundTop);
    }
    const int aDim = std::max(session.program().aDim, 1);
    if (ImGui::CollapsingHeader("Parameters", ImGuiTreeNodeFlags_DefaultOpen)) {
      if (static_cast<int>(s.params.size()) < aDim) s.params.resize(aDim, 0.0);
      for (int k = 1; k <= aDim; ++k) {
        ParamRange r = rangeOf(s, k);
        std::string label = "a[" + std::to_string(k) + "]";
        edited |= ImGui::SliderScalar(label.c_str(), ImGuiDataType_Double, &s.params[k - 1], &r.lo,
                                      &r.hi, "%.4f");
      }
    }
    if (ImGui::CollapsingHeader("Time", ImGuiTreeNodeFlags_DefaultOpen)) {
      TimeAnimation& t = session.time();
      ImGui::SliderInt("animates a[k]", &t.param, 1, aDim);
      ImGui::InputDouble("from", &t.lo);
      ImGui::InputDouble("to", &t.hi);
      ImGui::InputDouble("speed /s", &t.speed);
      ImGui::Checkbox("loop (else bounce)", &t.loop);
      if (ImGui::SliderScalar("time", ImGuiDataType_Double, &t.value, &t.lo, &t.hi, "%.4f"))
        session.setTime(t.value);
      if (ImGui::Button(t.playing ? "pause (Space)" : "play (Space)")) t.playing = !t.playing;
    }
    if (session.canCompare() && ImGui::CollapsingHeader("Compare")) {
      int mode = session.compareMode();
      bool pick = ImGui::RadioButton("off", &mode, 0);
      ImGui::SameLine();
      pick |= ImGui::RadioButton("side by side", &mode, 1);
      ImGui::SameLine();
      pick |= ImGui::RadioButton("diff", &mode, 2);
      if (pick) session.setCompareMode(mode);
      if (mode) ImGui::TextWrapped("%s", session.compareReport().c_str());
    }
    if (ImGui::CollapsingHeader("Save", ImGuiTreeNodeFlags_DefaultOpen)) {
      if (ImGui::Button("screenshot (P)"))
        session.requestScreenshot("frep_view_" + std::to_string(++saves_));
      ImGui::SameLine();
      if (ImGui::Button("save view")) {
        try {
          session.saveScene("frep_view_" + std::to_string(++saves_) + ".scene");
        } catch (const std::exception& e) {
          std::cerr << "view: save failed: " << e.what() << "\n";
        }
      }
    }
  }
  ImGui::End();
  if (edited) session.changed(true);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace frep::viewer

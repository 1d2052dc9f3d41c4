# viewer: `frep view`, the interactive window. Targets:
#   frep_imgui   Dear ImGui (Debian libimgui-dev) with its GLFW and OpenGL 3 backends, which
#                the package ships as sources in its examples folder
#   frep_viewer  window and input, orbit camera, adaptive scale, render thread, file watcher
#                and reload, script parser and runner, screenshots and saved views, HUD, panel
find_package(PkgConfig REQUIRED)
pkg_check_modules(ImGui REQUIRED IMPORTED_TARGET imgui)
find_package(glfw3 3.3 REQUIRED)
find_package(Threads REQUIRED)
set(imgui_backends /usr/share/doc/libimgui-dev/examples/backends CACHE PATH
  "folder of Dear ImGui's backend sources (imgui_impl_glfw.cpp, imgui_impl_opengl3.cpp)")
add_library(frep_imgui STATIC ${imgui_backends}/imgui_impl_glfw.cpp
  ${imgui_backends}/imgui_impl_opengl3.cpp)
target_include_directories(frep_imgui SYSTEM PUBLIC /usr/include/imgui/backends)
target_link_libraries(frep_imgui PUBLIC PkgConfig::ImGui glfw ${CMAKE_DL_LIBS})
target_compile_options(frep_imgui PRIVATE -w)
# The two backends each carry their own GL loader: they cannot share one compile unit.
set_target_properties(frep_imgui PROPERTIES UNITY_BUILD OFF)

add_library(frep_viewer
  orbit_camera.cpp
  adaptive_scale.cpp
  time_animation.cpp
  render_worker.cpp
  model_watcher.cpp
  script.cpp
  script_runner.cpp
  snapshot.cpp
  side_by_side.cpp
  hud.cpp
  window.cpp
  panel.cpp
  view_session.cpp
  viewer.cpp)
frep_headers(frep_viewer viewer)
target_link_libraries(frep_viewer PUBLIC frep_render frep_image frep_gpu_context
  PRIVATE frep_imgui glfw Threads::Threads)

# frep_scene: the scene description (header-only interfaces shared by both backends) and the
# scene-file parser. Its vectors are GLM's (header-only) and its ray method is hfc's
# (hfc/methods/ray_method.h), so every user gets both.
find_package(glm CONFIG REQUIRED)
add_library(frep_scene scene_file.cpp)
target_link_libraries(frep_scene PUBLIC glm::glm hfc_methods)

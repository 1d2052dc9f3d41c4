# frep_render: the scene description (header-only interfaces shared by both backends) and the
# scene-file parser. Its vectors are GLM's (header-only) and its ray method is hfc's
# (hfc/methods/ray_method.h), so every user gets both.
find_package(glm CONFIG REQUIRED)
add_library(frep_render scene_file.cpp auto_frame.cpp available_memory.cpp lane_op_bound.cpp)
frep_headers(frep_render render)
target_link_libraries(frep_render PUBLIC glm::glm hfc_methods)

# frep_scene: the scene description (header-only interfaces shared by both backends) and the
# scene-file parser.
add_library(frep_scene scene_file.cpp)

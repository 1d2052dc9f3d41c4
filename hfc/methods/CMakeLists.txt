# hfc_methods: the analytic (CSG of polynomials) and interval ray methods, CPU side and the
# GLSL they need, and the sign grid (interval-proven empty space for the sign search). No GL,
# no Embree.
find_package(Threads REQUIRED)
add_library(hfc_methods polynomial.cpp analytic.cpp analytic_glsl.cpp method_choice.cpp
  sign_grid.cpp)
target_link_libraries(hfc_methods PUBLIC hfc_ir hfc_eval PRIVATE Threads::Threads)

# hfc_methods: the analytic (CSG of polynomials) and interval ray methods, CPU side and the
# GLSL they need. No GL, no Embree.
add_library(hfc_methods polynomial.cpp analytic.cpp analytic_glsl.cpp method_choice.cpp)
target_link_libraries(hfc_methods PUBLIC hfc_ir)

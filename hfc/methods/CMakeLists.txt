# hfc_methods: the analytic (CSG of polynomials) and interval ray methods, CPU side and the
# GLSL they need, and the sign grid (interval-proven empty space for the sign search). No GL,
# no Embree.
find_package(Threads REQUIRED)
add_library(hfc_methods polynomial.cpp analytic.cpp analytic_glsl.cpp method_choice.cpp
  sign_grid.cpp span_walk.cpp span_walk_avx512.cpp span_walk_avx2.cpp)
# The packet walk (span_walk_step.h) once per instruction set, chosen at run time. Each must
# round as the scalar walk does (no contraction to FMA); without trapping math the compiler
# may compute both arms of its selects, which vectorises the loop and gives the same results.
set(span_walk_flags -ffp-contract=off -fno-trapping-math)
set_source_files_properties(span_walk.cpp PROPERTIES COMPILE_OPTIONS "${span_walk_flags}")
set_source_files_properties(span_walk_avx512.cpp PROPERTIES COMPILE_OPTIONS
  "${span_walk_flags};-mavx512f;-mavx512vl;-mavx512bw;-mavx512dq;-mavx2;-mfma;-mprefer-vector-width=512")
set_source_files_properties(span_walk_avx2.cpp PROPERTIES COMPILE_OPTIONS
  "${span_walk_flags};-mavx2;-mfma")
target_link_libraries(hfc_methods PUBLIC hfc_ir hfc_eval PRIVATE Threads::Threads)

# hfc_methods: the analytic (CSG of polynomials) and interval ray methods, CPU side and the
# GLSL they need, and the sign grid (interval-proven empty space for the sign search). No GL,
# no Embree.
find_package(Threads REQUIRED)
add_library(hfc_methods polynomial.cpp analytic.cpp analytic_glsl.cpp method_choice.cpp
  sign_grid.cpp span_walk.cpp span_walk_avx512.cpp span_walk_avx2.cpp
  analytic_packet.cpp analytic_packet_avx512.cpp analytic_packet_avx2.cpp
  cell_tapes.cpp cell_tape_evaluator.cpp prune_mask.cpp float_range.cpp
  double_resample.cpp span_cull.cpp)
# The packet kernels (span_walk_step.h, analytic_packet_lanes.h) once per instruction set,
# chosen at run time. Each must round as its scalar twin does (no contraction to FMA);
# without trapping math (and errno from sqrt) the compiler may compute both arms of their
# selects, which vectorises the loops and gives the same results.
set(packet_flags -ffp-contract=off -fno-trapping-math -fno-math-errno)
set(avx512_flags -mavx512f -mavx512vl -mavx512bw -mavx512dq -mavx2 -mfma -mprefer-vector-width=512)
foreach(kernel span_walk analytic_packet)
  set_source_files_properties(${kernel}.cpp PROPERTIES COMPILE_OPTIONS "${packet_flags}")
  set_source_files_properties(${kernel}_avx512.cpp PROPERTIES COMPILE_OPTIONS
    "${packet_flags};${avx512_flags}")
  set_source_files_properties(${kernel}_avx2.cpp PROPERTIES COMPILE_OPTIONS
    "${packet_flags};-mavx2;-mfma")
endforeach()
frep_headers(hfc_methods hfc/methods)
target_link_libraries(hfc_methods PUBLIC hfc_ir hfc_eval PRIVATE hfc_batch hfc_passes Threads::Threads)

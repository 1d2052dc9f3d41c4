# hfc_batch: the float SIMD batch evaluator. The interpreter (run_kernels.h) is compiled three
# times with different ISA flags and chosen at run time (dispatch.cpp); vector math comes from
# glibc's libmvec.
add_library(hfc_batch
  batch_evaluator.cpp
  lir_lower.cpp
  tape_build.cpp
  dispatch.cpp
  simd_variant.cpp
  run_avx512.cpp
  run_avx2.cpp
  run_generic.cpp
)
set(hfc_batch_fast -O3 -fno-math-errno -fno-trapping-math)
set_source_files_properties(run_avx512.cpp PROPERTIES COMPILE_OPTIONS
  "${hfc_batch_fast};-Wno-maybe-uninitialized;-mavx512f;-mavx512dq;-mavx512vl;-mavx512bw;-mfma;-mavx2;-mprefer-vector-width=512")
set_source_files_properties(run_avx2.cpp PROPERTIES COMPILE_OPTIONS
  "${hfc_batch_fast};-mavx2;-mfma")
set_source_files_properties(run_generic.cpp PROPERTIES COMPILE_OPTIONS "${hfc_batch_fast}")
frep_headers(hfc_batch hfc/batch)
target_link_libraries(hfc_batch PUBLIC hfc_ir PRIVATE hfc_eval mvec m)

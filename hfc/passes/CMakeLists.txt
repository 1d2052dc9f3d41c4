# hfc_passes: the IR optimisation passes (one file per pass) and the pipeline.
add_library(hfc_passes
  rewrite.cpp
  forward_stores.cpp
  fold_constants.cpp
  cse.cpp
  dce.cpp
  strip_hints.cpp
  unroll_loops.cpp
  if_convert.cpp
  cap_runaway_loops.cpp
  optimize.cpp
)
frep_headers(hfc_passes hfc/passes)
target_link_libraries(hfc_passes PUBLIC hfc_ir PRIVATE hfc_eval)

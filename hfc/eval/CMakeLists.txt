# hfc_eval: the CPU point, interval and gradient evaluators over the IR.
add_library(hfc_eval
  control_map.cpp
  point_evaluator.cpp
  gradient_evaluator.cpp
  interval_math.cpp
  interval_evaluator.cpp
  value_program.cpp
)
frep_headers(hfc_eval hfc/eval)
target_link_libraries(hfc_eval PUBLIC hfc_ir)

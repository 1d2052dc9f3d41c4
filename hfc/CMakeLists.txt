# hfc: the HyperFun compiler. Sub-modules, each its own target:
#   ir (IR + op table), front (lexer/parser/AST), lib (hfLib as IR builders), lower (AST->IR),
#   passes (optimisations), eval (CPU evaluators), glsl (GLSL emitter), methods (analytic and
#   interval ray methods), batch (SIMD float evaluator), and the hfc command.
add_library(hfc_ir ir/ir.cpp)
frep_headers(hfc_ir hfc/ir)
foreach(sub passes eval batch front lib lower glsl methods cli)
  add_subdirectory(${sub})
endforeach()

# hfc_front: lexer, parser (with error recovery), AST and the diagnostics sink.
add_library(hfc_front
  source.cpp
  diagnostics.cpp
  token.cpp
  lexer.cpp
  parser.cpp
  parser_expr.cpp
  ast_dump.cpp
  vm_parser.cpp
)
frep_headers(hfc_front hfc/front)
target_link_libraries(hfc_front PUBLIC hfc_ir)

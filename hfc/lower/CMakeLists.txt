# hfc_lower: AST -> IR lowering and the compiler's front door (hfc/compile.h), which runs the
# optimisation passes.
add_library(hfc_lower
  lower.cpp
  compile.cpp
)
frep_headers(hfc_lower hfc/lower hfc/compile.h)
target_link_libraries(hfc_lower PUBLIC hfc_front hfc_ir PRIVATE hfc_lib hfc_passes)

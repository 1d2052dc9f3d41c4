# hfc_lower: AST -> IR lowering and the compiler's front door (hfc/compile.h).
add_library(hfc_lower
  lower.cpp
  compile.cpp
)
target_link_libraries(hfc_lower PUBLIC hfc_front hfc_ir)
if(TARGET hfc_lib)
  target_link_libraries(hfc_lower PUBLIC hfc_lib)
endif()
if(TARGET hfc_passes)
  target_link_libraries(hfc_lower PUBLIC hfc_passes)
  target_compile_definitions(hfc_lower PRIVATE HFC_HAVE_PASSES=1)
endif()

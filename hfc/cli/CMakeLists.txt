# The hfc command (build/bin/hfc) and hfc_conform, the conformance runner it and the tests use.
if(TARGET hfc_eval)
  add_library(hfc_conform conformance.cpp)
  target_link_libraries(hfc_conform PUBLIC hfc_lower hfc_eval)

  add_executable(hfc main.cpp)
  target_link_libraries(hfc PRIVATE hfc_conform hfc_lower hfc_eval)
  if(TARGET hfc_glsl)
    target_link_libraries(hfc PRIVATE hfc_glsl)
    target_compile_definitions(hfc PRIVATE HFC_HAVE_GLSL=1)
  endif()
endif()

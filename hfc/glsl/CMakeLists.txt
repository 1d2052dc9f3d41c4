# hfc_glsl: GLSL 4.50 from the IR (value, attributes, gradient and interval forms).
# The prelude .glsl files are embedded at build time.
set(glsl_prelude_sources)
foreach(part value dual interval double double_dual)
  set(in ${CMAKE_CURRENT_SOURCE_DIR}/prelude/${part}.glsl)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/prelude_${part}.cpp)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DIN=${in} -DOUT=${out} -DNAME=kPrelude_${part}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_glsl.cmake
    DEPENDS ${in} ${CMAKE_CURRENT_SOURCE_DIR}/embed_glsl.cmake
    COMMENT "Embedding GLSL prelude ${part}.glsl")
  list(APPEND glsl_prelude_sources ${out})
endforeach()

add_library(hfc_glsl
  glsl_writer.cpp
  glsl_walker.cpp
  glsl_value_form.cpp
  glsl_gradient_form.cpp
  glsl_interval_form.cpp
  glsl_precision.cpp
  glsl_emitter.cpp
  glsl_log_map.cpp
  guarded_value.cpp
  ${glsl_prelude_sources})
frep_headers(hfc_glsl hfc/glsl)
target_link_libraries(hfc_glsl PUBLIC hfc_ir)

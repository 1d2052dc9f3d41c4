# frep/app: the `frep` command (build/bin/frep) and frep_compare, the layer comparison that
# tests call directly. The backends and the compiler are linked only when their targets
# exist, so frep builds (and says what is missing) before they land.
add_library(frep_compare compare.cpp)

add_executable(frep
  main.cpp
  options.cpp
  render_job.cpp
  backend.cpp
  render_command.cpp
  compare_options.cpp
  compare_command.cpp
  validate_command.cpp)
target_link_libraries(frep PRIVATE frep_compare frep_scene frep_image)
if(TARGET hfc_lower)
  target_link_libraries(frep PRIVATE hfc_lower hfc_methods)
  target_compile_definitions(frep PRIVATE FREP_HAVE_HFC)
endif()
if(TARGET frep_gpu)
  target_link_libraries(frep PRIVATE frep_gpu)
  target_compile_definitions(frep PRIVATE FREP_HAVE_GPU)
endif()
if(TARGET frep_cpu)
  target_link_libraries(frep PRIVATE frep_cpu)
  target_compile_definitions(frep PRIVATE FREP_HAVE_CPU)
endif()

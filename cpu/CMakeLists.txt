# cpu: the Embree CPU renderer (frep_cpu). Needs the batch evaluator (fast mode) and the point
# and gradient evaluators (reference mode) from hfc; until those targets exist the module is
# skipped (configuration stays valid).
if(NOT TARGET hfc_batch AND EXISTS ${PROJECT_SOURCE_DIR}/hfc/batch/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/hfc/batch ${PROJECT_BINARY_DIR}/hfc/batch)  # not in hfc/ (yet)
endif()
if(NOT TARGET hfc_batch OR NOT TARGET hfc_eval)
  message(STATUS "cpu: hfc_batch or hfc_eval not there yet; frep_cpu not built")
  return()
endif()
find_package(embree 3 REQUIRED)
find_package(Threads REQUIRED)
add_library(frep_cpu
  approx_kernel.cpp
  cpu_renderer.cpp
  embree_device.cpp
  method_kernel.cpp
  method_select.cpp
  ray_search.cpp
  reference_kernel.cpp
  secondary_rays.cpp
  skip_proxy.cpp
  tile_renderer.cpp
  user_geometry.cpp)
# No FMA contraction: a sample point o + (t0 + k step) d must round the same way whether the
# compiler puts it in a vector loop body or its scalar tail, or the result would depend on how
# the samples were batched. No errno from the math functions and no trapping math (we never
# enable floating-point exceptions): a square root is then one instruction, and loops with
# selects over rays (primary directions) vectorise. Neither changes a result.
target_compile_options(frep_cpu PRIVATE -ffp-contract=off -fno-math-errno -fno-trapping-math)
target_link_libraries(frep_cpu PUBLIC hfc_ir frep_scene
  PRIVATE hfc_batch hfc_eval hfc_methods embree Threads::Threads)
if(TARGET frep_image)  # loadEnvironmentMap (cube maps for secondary rays)
  target_link_libraries(frep_cpu PRIVATE frep_image)
endif()

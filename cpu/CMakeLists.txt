# cpu: the Embree CPU renderer (frep_cpu): the batch evaluator in Embree user-geometry
# callbacks (fast mode), the point and gradient evaluators in double (reference mode).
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
frep_headers(frep_cpu cpu)
# frep_image: loadEnvironmentMap (cube maps for secondary rays)
target_link_libraries(frep_cpu PUBLIC hfc_ir frep_render
  PRIVATE hfc_batch hfc_eval hfc_methods frep_image embree Threads::Threads)

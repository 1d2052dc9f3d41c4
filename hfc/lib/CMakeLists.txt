# hfc_lib: the callable function table (HyperFun built-ins and hfLib) as IR builders.
add_library(hfc_lib
  library.cpp lib_util.cpp builtins.cpp primitives.cpp distance_prims.cpp operations.cpp
  sardf.cpp space_maps.cpp skeletal.cpp convolution.cpp convolution_shapes.cpp noise.cpp
  perlin.cpp bezier.cpp attributes.cpp colour_maps.cpp)
frep_headers(hfc_lib hfc/lib)
target_link_libraries(hfc_lib PUBLIC hfc_ir)

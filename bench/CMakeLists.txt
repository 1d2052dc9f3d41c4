# Benchmarks (not tests): one sub-folder per area; their own helpers are included as
# "bench/<area>/x.h".
frep_directory_headers(frep_bench bench)
foreach(area eval methods render)
  add_subdirectory(${area})
endforeach()

# tests/fuzz: libFuzzer targets, built only with -DFREP_FUZZ=ON and clang (Debian clang-15 and
# libfuzzer-15-dev; the top CMakeLists.txt then instruments every library for coverage and
# turns on ASan and UBSan). tests/fuzz/run_fuzz.sh seeds and runs them; docs/robustness.md
# lists what each checks and how long each ran.
if(NOT FREP_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "FREP_FUZZ needs clang (CXX=clang++-15 CC=clang-15)")
endif()

function(frep_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()

frep_fuzz_target(fuzz_model hfc_lower hfc_eval)
frep_fuzz_target(fuzz_opt_diff hfc_lower hfc_eval)
frep_fuzz_target(fuzz_interval hfc_lower hfc_eval)
frep_fuzz_target(fuzz_batch_diff hfc_lower hfc_eval hfc_batch hfc_methods)
frep_fuzz_target(fuzz_analytic_diff hfc_lower hfc_eval hfc_methods)
frep_fuzz_target(fuzz_glsl hfc_lower hfc_glsl)
frep_fuzz_target(fuzz_scene frep_render)
frep_fuzz_target(fuzz_image frep_image)

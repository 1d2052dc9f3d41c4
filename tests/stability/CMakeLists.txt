# The ray-surface semantics on the stability suite (assets/models/stability) and on small
# models of each rule (docs/ray_methods.md): GPU against CPU per method on every case, the
# default method against the reference, a zero touched without a sign change, NaN and run-time
# domain errors, loop caps and their cost, the compile-time warning for a constant index out
# of range; runaway loops capped at once by the compiler on every path; float overflow (the
# double re-evaluation of non-finite samples, and which models get it) and an attribute with
# no value; span culling (the same hits with fewer samples). The GPU instances skip
# only where no GL context can be made.
add_executable(stability_tests stability_agreement_test.cpp semantics_test.cpp
               runaway_loop_test.cpp interval_cap_test.cpp attribute_domain_test.cpp
               overflow_test.cpp float_range_test.cpp span_cull_test.cpp)
target_link_libraries(stability_tests PRIVATE frep_test_backends frep_compare hfc_lower
                      hfc_eval hfc_batch hfc_glsl hfc_methods frep_render GTest::gtest_main)
target_compile_definitions(stability_tests PRIVATE
  FREP_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../assets")
gtest_discover_tests(stability_tests PROPERTIES LABELS render ENVIRONMENT "LP_NUM_THREADS=2"
                     DISCOVERY_TIMEOUT 60)

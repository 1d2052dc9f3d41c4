# Tape pruning per cell: images with pruning on and off agree on every model of assets/models
# (and the stability suite when present), and on the peer models of ../shared when present.
add_executable(prune_render_tests prune_render_test.cpp)
target_link_libraries(prune_render_tests PRIVATE frep_cpu hfc_lower hfc_batch frep_render GTest::gtest_main)
frep_headers(prune_render_tests bench/eval/random_model.h)
target_compile_definitions(prune_render_tests PRIVATE
  FREP_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  FREP_PEER_SCENES="${PROJECT_SOURCE_DIR}/bench/render/peer" FREP_SHARED_DIR="${FREP_SHARED_DIR}")
gtest_discover_tests(prune_render_tests PROPERTIES LABELS render)

# The GPU's pruned search and guarded shader against its plain search (skipped without a GL
# context), and the prune mask and guarded emitter on hand-built models.
add_executable(gpu_prune_tests gpu_prune_test.cpp)
target_link_libraries(gpu_prune_tests PRIVATE frep_gpu hfc_lower frep_render GTest::gtest_main)
target_compile_definitions(gpu_prune_tests PRIVATE FREP_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(gpu_prune_tests PROPERTIES LABELS render ENVIRONMENT "LP_NUM_THREADS=2")

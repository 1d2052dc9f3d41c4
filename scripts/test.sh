#!/usr/bin/env bash
# Builds frep (scripts/setup.sh: packages, configure, build), checks the C++ style with
# clang-format (.clang-format) and runs every test. xvfb-run is installed by setup for the
# tests that open a window. Then the compiler's unit, language and golden tests once more,
# built with ASan and UBSan in build-asan-subset/ (the sanitized subset CI runs; a report
# fails the run).
#
# scripts/test.sh --sanitize: instead, an ASan+UBSan build in build-asan/
# (-DFREP_SANITIZE=address,undefined) and the unit, lang and golden tests and the CPU render
# tests under it (those that open a GL context, GlslGl and the GPU renders, are left out:
# Mesa's JIT is not instrumented and the driver keeps allocations until exit). Any report
# fails the run (docs/robustness.md).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--sanitize" ]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DFREP_SANITIZE=address,undefined -DFREP_UNITY_BUILD=ON
  ninja -C build-asan
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
    ctest --test-dir build-asan -L 'unit|lang|golden' -E 'GlslGl' --output-on-failure -j "$(nproc)"
  # Leaks are not checked here: the drivers and TBB keep allocations until exit. The memory
  # refusal test runs frep under `ulimit -v`, in which ASan cannot reserve its shadow memory.
  ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
    ctest --test-dir build-asan -L render \
    -E '[Gg]pu|GPU|[Vv]alidat|[Ww]indow|[Vv]iew|RenderPastTheMemoryIsRefused' \
    --output-on-failure -j "$(nproc)"
  exit 0
fi
scripts/setup.sh
scripts/check_format.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"

# The sanitized subset: the front end, passes, library, point, interval and gradient
# evaluators and the GLSL emitter, which build in minutes (the SIMD kernels of hfc/batch, and
# so the methods and renderers, take far longer instrumented: --sanitize covers those).
subset=(eval_tests passes_tests front_tests lower_tests lib_tests lib_compile_tests
  glsl_golden_tests)
# -O1 without debug information: the reports still name the functions, at half the build.
cmake -S . -B build-asan-subset -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE=-O1 \
  -DFREP_SANITIZE=address,undefined -DFREP_UNITY_BUILD=ON
ninja -C build-asan-subset "${subset[@]}"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in "${subset[@]}"; do
  echo "sanitized: $t"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 build-asan-subset/bin/"$t" --gtest_brief=1
done

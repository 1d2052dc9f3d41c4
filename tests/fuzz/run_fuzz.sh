#!/usr/bin/env bash
# Seeds and runs the libFuzzer targets of a -DFREP_FUZZ=ON build, each for SECONDS (default
# 300) of wall time: corpus/NAME in the build folder (seeded from assets/models/, and for the
# scene and image targets from assets/scenes/ and assets/env/), with the conformance cases of
# ../shared read at run time as a second, read-only corpus. Prints each target's last status
# line (exec count) and leaves crash-*/timeout-* files in the build folder on a finding.
# Usage: tests/fuzz/run_fuzz.sh BUILD_DIR [SECONDS] [TARGET...]
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="$(cd "$1" && pwd)"
seconds="${2:-300}"
shift $(( $# >= 2 ? 2 : 1 ))
targets=("$@")
[ ${#targets[@]} -gt 0 ] ||
  targets=(fuzz_model fuzz_opt_diff fuzz_interval fuzz_batch_diff fuzz_analytic_diff fuzz_glsl
    fuzz_scene fuzz_image)
shared="$root/../shared/conformance/cases"
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  mkdir -p "$corpus"
  extra=()
  case "$t" in
    fuzz_scene) cp -n "$root"/assets/scenes/*.scene "$corpus"/ 2>/dev/null || true ;;
    fuzz_image) find "$root/assets/env" -type f -exec cp -n {} "$corpus"/ \; ;;
    fuzz_analytic_diff) ;;  # its input is a byte string of choices, not a model: no seeds
    *)
      cp -n "$root"/assets/models/*.hf "$corpus"/
      [ -d "$shared" ] && extra=("$shared")
      ;;
  esac
  echo "== $t: ${seconds}s"
  (cd "$build" && ASAN_OPTIONS=detect_leaks=0 "$build/bin/$t" -max_total_time="$seconds" \
     -max_len=8192 -timeout=20 -rss_limit_mb=4096 -print_final_stats=1 "$corpus" \
     "${extra[@]}" 2>&1 | tee "$build/fuzz_$t.log" | grep -E "^#[0-9]+.*(DONE|pulse)|stat::number_of_executed_units|ERROR|crash-|timeout-" | tail -4)
done

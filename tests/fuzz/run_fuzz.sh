#!/usr/bin/env bash
# Seeds and runs the libFuzzer targets of a -DFREP_FUZZ=ON build, each until it has used
# SECONDS (default 300) of CPU time, so that a loaded machine still gives each target its
# budget; it is then interrupted and prints its final stats: corpus/NAME in the build folder (seeded from assets/models/, and for the
# scene and image targets from assets/scenes/ and assets/env/), with the conformance cases of
# ../shared read at run time as a second, read-only corpus. Prints each target's last status
# line (exec count) and leaves crash-*/timeout-* files in the build folder on a finding; the
# exit status is non-zero if any target found something.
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
ticks=$(getconf CLK_TCK)
found=0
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
  echo "== $t: ${seconds} CPU-s"
  log="$build/fuzz_$t.log"
  (cd "$build" && exec env ASAN_OPTIONS=detect_leaks=0 "$build/bin/$t" -max_len=8192 -timeout=20 \
     -rss_limit_mb=4096 -print_final_stats=1 "$corpus" "${extra[@]}" >"$log" 2>&1) &
  pid=$!
  while kill -0 "$pid" 2>/dev/null; do
    # utime, stime, and the waited-for children's (fuzz_glsl runs glslangValidator).
    used=$(awk -v tck="$ticks" '{ print int(($14 + $15 + $16 + $17) / tck) }' "/proc/$pid/stat" \
      2>/dev/null || echo 0)
    if [ "$used" -ge "$seconds" ]; then kill -INT "$pid" 2>/dev/null || true; break; fi
    sleep 5
  done
  rc=0
  wait "$pid" || rc=$?
  grep -E "^#[0-9]+.*(DONE|pulse)|stat::number_of_executed_units|ERROR|crash-|timeout-" "$log" |
    tail -4
  # 72 is libFuzzer's exit status when interrupted, which is how a target's budget ends.
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 72 ]; then
    echo "== $t: finding (exit $rc), see $log"
    found=1
  fi
done
exit "$found"

#!/bin/sh
# The render-speed benchmark (primary rays): `frep render --frames N` on the five Table 1 models at
# 256x256 on both backends, as a table beside the paper's figures (fps).
#   bench/render/run_render_bench.sh [BUILD_DIR] [FRAMES] [SIZE]
# BUILD_DIR defaults to build; the frep command is BUILD_DIR/bin/frep. The CPU backend's peak
# memory at 1024x1024 is measured with cpu_render_bench (getrusage ru_maxrss) when built.
set -u
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
frames=${2:-10}
size=${3:-256}
frep=$build/bin/frep
[ -x "$frep" ] || { echo "no frep command at $frep" >&2; exit 1; }

# model, then the paper's GPU(P) and CPU columns (Table 1, fps)
models="cup:120:0.41 metamorphosis:30:0.3 fractal:17:0.12 noise_csg:60:0.35 shikki:4:0.01"

printf '%-14s %12s %9s %12s %9s %10s %9s\n' model gpu_ms gpu_fps cpu_ms cpu_fps paper_gpuP paper_cpu
for entry in $models; do
  m=${entry%%:*}; rest=${entry#*:}; pg=${rest%%:*}; pc=${rest#*:}
  for backend in gpu cpu; do
    line=$("$frep" render "$root/assets/models/$m.hf" --backend $backend --frames "$frames" \
             --size "${size}x${size}" 2>/dev/null | grep '^frames=')
    ms=$(echo "$line" | sed -n 's/.*median_ms=\([0-9.]*\).*/\1/p')
    fps=$(echo "$line" | sed -n 's/.*fps=\([0-9.]*\).*/\1/p')
    dev=$(echo "$line" | sed -n 's/.*device=//p')
    eval "ms_$backend=\${ms:-n/a}; fps_$backend=\${fps:-n/a}"
    [ -n "$dev" ] && eval "dev_$backend=\"\$dev\""
  done
  printf '%-14s %12s %9s %12s %9s %10s %9s\n' "$m" "$ms_gpu" "$fps_gpu" "$ms_cpu" "$fps_cpu" "$pg" "$pc"
done
echo "gpu: ${dev_gpu:-n/a}"
echo "cpu: ${dev_cpu:-n/a}"

if [ -x "$build/bin/cpu_render_bench" ]; then
  echo "CPU peak memory at 1024x1024 (one frame per model, one process each):"
  for entry in $models; do
    m=${entry%%:*}
    "$build/bin/cpu_render_bench" --size 1024 --frames 1 "$m" | awk -v m="$m" '$1 == m { print "  " m ": " $NF " MB" }'
  done
fi

#!/usr/bin/env bash
# The GPU figures on a lent NVIDIA machine, in one run of at most 8 minutes: build frep
# (CMake + Ninja, Release), then `frep bench table1` at 256x256 and at 1920x1080 and
# `frep validate` on the five Table 1 models, all through the EGL device platform
# (--context egl-device). Every step is fail-soft: it logs, records its status and the next
# one runs. Everything is written in a scratch folder; $OUT (default: ./device-out) receives
# at most 8 files: summary.txt (each step's status, the tables, the validate reports),
# machine.txt, results.tgz (every log and table) and the charts and CSVs of the two tables.
#
#   bench/device/run.sh [FRAMES]        FRAMES: timed frames per table1 cell (default 30)
#
# Environment: OUT (results folder), FREP_DEVICE_BUILD (build folder, default build-device),
# FREP_DEVICE_FRAMES_HD (frames at 1920x1080, default 10), FREP_DEVICE_BUDGET_S (seconds for
# the whole script, default 470), FREP_DEVICE_CONTEXT (default egl-device).
# Where the machine lacks the GL loaders, carry .gl/*.deb (they are unpacked into /); a
# prebuilt build folder may be carried as FREP_DEVICE_BUILD, its bin/frep then used when the
# build fails; a folder .device-libs/ of shared libraries is put on LD_LIBRARY_PATH.
set -u
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
final=${OUT:-$root/device-out}
out=$(mktemp -d /tmp/frep-device.XXXXXX)
mkdir -p "$final"
frames=${1:-30}
frames_hd=${FREP_DEVICE_FRAMES_HD:-10}
build=${FREP_DEVICE_BUILD:-$root/build-device}
context=${FREP_DEVICE_CONTEXT:-egl-device}
budget=${FREP_DEVICE_BUDGET_S:-470}
start=$(date +%s)
summary=$out/summary.txt
: >"$summary"

left() { echo $((budget - ($(date +%s) - start))); }
note() { echo "$*" | tee -a "$summary"; }
# step NAME SECONDS CMD...: runs CMD with its output in $out/NAME.log, at most SECONDS (and
# never past the budget), and notes the outcome.
step() {
  local name=$1 limit=$2
  shift 2
  local l
  l=$(left)
  if [ "$l" -le 5 ]; then note "$name: skipped (budget spent)"; return 1; fi
  [ "$limit" -gt "$l" ] && limit=$l
  local t0=$(date +%s)
  timeout -k 5 "$limit" "$@" >"$out/$name.log" 2>&1
  local rc=$?
  note "$name: rc=$rc ($(( $(date +%s) - t0 )) s)$([ $rc -eq 124 ] && echo ', timed out')"
  return $rc
}

# The machine: GPU, driver, EGL vendors.
{
  date -u +%FT%TZ
  uname -a
  nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv 2>&1 || true
  ls /usr/share/glvnd/egl_vendor.d /usr/local/nvidia/share/glvnd/egl_vendor.d 2>&1 || true
  nproc
} >"$out/machine.txt" 2>&1

# GL loaders carried as packages (see the device notes): unpacked into / once.
if ls .gl/*.deb >/dev/null 2>&1; then
  for f in .gl/*.deb; do dpkg -x "$f" / 2>>"$out/gl-unpack.log"; done
  ldconfig 2>>"$out/gl-unpack.log"
fi
if [ -d /usr/local/nvidia/share/glvnd/egl_vendor.d ] && [ -z "${__EGL_VENDOR_LIBRARY_FILENAMES:-}" ]; then
  export __EGL_VENDOR_LIBRARY_FILENAMES=/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json
fi
[ -d "$root/.device-libs" ] && export LD_LIBRARY_PATH="$root/.device-libs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"

# Build: only the frep command, Release.
jobs=$(nproc 2>/dev/null || echo 4)
if step configure 120 cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release; then
  step build 300 cmake --build "$build" --target frep -j "$jobs"
fi
frep=$build/bin/frep
if [ ! -x "$frep" ]; then
  note "no frep at $frep: nothing to run"
  tar -czf "$final/results.tgz" -C "$out" . 2>/dev/null
  cp "$summary" "$out/machine.txt" "$final/" 2>/dev/null
  exit 1
fi
step version 20 "$frep" --version

# Table 1 at 256x256 and 1920x1080 on the GPU backend (the CPU column is not this machine's
# point, and its 1920x1080 cells would not fit the budget), then the CPU at 256x256.
step table1_256 150 "$frep" bench table1 --backends gpu --context "$context" \
  --frames "$frames" -o "$out/table1_256"
step table1_1080 150 "$frep" bench table1 --backends gpu --context "$context" --size 1920x1080 \
  --frames "$frames_hd" -o "$out/table1_1080"

# GPU against CPU on each model through the EGL device platform.
for m in cup metamorphosis fractal noise_csg shikki; do
  step "validate_$m" 40 "$frep" validate "assets/models/$m.hf" --context "$context"
done
step table1_256_cpu 90 "$frep" bench table1 --backends cpu --frames 5 --warmups 1 \
  -o "$out/table1_256_cpu"

# Back to the caller: the tables' Markdown in the summary, at most 8 files under $OUT.
for d in table1_256 table1_1080 table1_256_cpu; do
  [ -f "$out/$d/table1.md" ] && { echo; cat "$out/$d/table1.md"; } >>"$summary"
done
for m in cup metamorphosis fractal noise_csg shikki; do
  [ -f "$out/validate_$m.log" ] && { echo; echo "## validate $m"; cat "$out/validate_$m.log"; } >>"$summary"
done
note "total $(( $(date +%s) - start )) s"
tar -czf "$final/results.tgz" -C "$out" . 2>/dev/null
cp "$summary" "$out/machine.txt" "$final/" 2>/dev/null
for d in table1_256 table1_1080; do
  for f in table1.png table1.csv; do
    [ -f "$out/$d/$f" ] && cp "$out/$d/$f" "$final/${d}_$f"
  done
done
cat "$summary"

#!/bin/sh
# The render-speed benchmark, now `frep bench table1` (docs/bench.md): the five Table 1 models
# in GPU(P) and GPU(S) mode on both backends beside the paper's figures, written as
# OUT/table1.md, .csv, .json and table1.png.
#   bench/render/run_render_bench.sh [BUILD_DIR] [FRAMES] [SIZE] [OUT]
# BUILD_DIR defaults to build; FRAMES to 30; SIZE (square) to 256; OUT to bench-out/table1.
set -u
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
frames=${2:-30}
size=${3:-256}
out=${4:-bench-out/table1}
frep=$build/bin/frep
[ -x "$frep" ] || { echo "no frep command at $frep" >&2; exit 1; }
"$frep" bench table1 --frames "$frames" --size "${size}x${size}" -o "$out" && cat "$out/table1.md"

#!/usr/bin/env bash
# Fails when a C++ source differs from what clang-format makes of it (.clang-format at the
# repository root). With --fix, formats them in place instead.
# Usage: scripts/check_format.sh [--fix]
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t sources < <(git ls-files '*.h' '*.cpp')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${sources[@]}"
  exit 0
fi
if ! clang-format --dry-run --Werror "${sources[@]}"; then
  echo "check_format: the files above are not formatted; scripts/check_format.sh --fix formats them" >&2
  exit 1
fi
echo "check_format: ${#sources[@]} C++ sources formatted"

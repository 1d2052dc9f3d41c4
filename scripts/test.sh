#!/usr/bin/env bash
# Builds frep (scripts/setup.sh: packages, configure, build), checks the C++ style with
# clang-format (.clang-format) and runs every test. xvfb-run is installed by setup for the
# tests that open a window.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/check_format.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"

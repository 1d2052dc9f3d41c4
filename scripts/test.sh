#!/usr/bin/env bash
# Builds frep (scripts/setup.sh: packages, configure, build) and runs every test.
# xvfb-run is installed by setup for the tests that open a window.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"

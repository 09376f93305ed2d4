#!/usr/bin/env bash
# Configures and builds the native CLI (build/primseg), the test suite and the benchmarks.
# PRIMSEG_BUILD_DIR overrides the build directory (default: build).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
build_dir="${PRIMSEG_BUILD_DIR:-build}"

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j2

#!/usr/bin/env bash
# Builds the wasm module (core + embind bindings) with Debian's Emscripten and copies the ES module
# and its .wasm to web/public/wasm/, where the web app's worker and the node tests load them.
# Usage: scripts/build-wasm.sh [BUILD_DIR]   (default: build-wasm)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${1:-$ROOT/build-wasm}"
OUT_DIR="$ROOT/web/public/wasm"
# Emscripten's JS optimiser needs acorn, which Debian installs under /usr/share/nodejs.
export NODE_PATH="/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}"
# Debian's emscripten keeps its library cache in a system folder; when that is not writable
# (a normal user), work on a private copy so that embind's libraries can be built into it.
SYSTEM_CACHE=/usr/share/emscripten/cache
if [ -z "${EM_CACHE:-}" ] && [ -d "$SYSTEM_CACHE" ] && [ ! -w "$SYSTEM_CACHE" ]; then
  export EM_CACHE="$HOME/.cache/primseg-emscripten"
  if [ ! -d "$EM_CACHE/sysroot" ]; then
    mkdir -p "$EM_CACHE"
    cp -r "$SYSTEM_CACHE/." "$EM_CACHE/"
  fi
fi

if ! command -v emcmake >/dev/null 2>&1; then
  echo "build-wasm: emcmake not found; run scripts/setup.sh (installs Debian's emscripten)" >&2
  exit 1
fi

# The Emscripten toolchain confines find_package to its sysroot; Eigen is header-only, so point
# CMake at the host's copy.
EIGEN_CMAKE_DIR="$(dirname "$(find /usr/share /usr/lib -name Eigen3Config.cmake -print -quit 2>/dev/null)")"
emcmake cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release \
  -DEigen3_DIR="$EIGEN_CMAKE_DIR" -DCMAKE_FIND_ROOT_PATH_MODE_PACKAGE=BOTH >/dev/null
cmake --build "$BUILD_DIR" --target primseg_wasm -j"${PRIMSEG_JOBS:-2}"
mkdir -p "$OUT_DIR"
cp "$BUILD_DIR/primseg_wasm.js" "$BUILD_DIR/primseg_wasm.wasm" "$OUT_DIR/"
echo "build-wasm: $OUT_DIR/primseg_wasm.js ($(stat -c %s "$OUT_DIR/primseg_wasm.wasm") bytes of wasm)"

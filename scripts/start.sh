#!/usr/bin/env bash
# `npm start`: set everything up and run the main job.
# For now the main job is the native CLI on the bundled sample; the browser issue replaces the
# last section with: build the wasm module, then serve the web app and print its URL.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
build_dir="${PRIMSEG_BUILD_DIR:-build}"

# 1. Setup (system packages, node_modules) -- only what is missing.
bash scripts/setup.sh

# 2. Native build.
bash scripts/build-native.sh

# 3. Main job: segment the bundled sample and write its results next to the build.
sample="samples/joint.off"
"$build_dir/primseg" segment "$sample" --json "$build_dir/joint.json" --ply "$build_dir/joint.ply"
printf '\nOpen %s in MeshLab/Blender to see the clusters; %s holds the full result.\n' \
  "$build_dir/joint.ply" "$build_dir/joint.json"

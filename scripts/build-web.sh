#!/usr/bin/env bash
# Builds everything the browser needs: the wasm module (scripts/build-wasm.sh), the web app
# (web/dist/app) and the embeddable viewer library (web/dist/lib, with the wasm next to it).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
bash scripts/build-wasm.sh
if [ ! -x node_modules/.bin/vite ]; then
  npm ci --no-audit --no-fund
fi
node_modules/.bin/vite build --config web/vite.config.js --logLevel warn
node_modules/.bin/vite build --config web/vite.lib.config.js --logLevel warn
mkdir -p web/dist/lib/wasm
cp web/public/wasm/primseg_wasm.js web/public/wasm/primseg_wasm.wasm web/dist/lib/wasm/
echo "build-web: web/dist/app (app) and web/dist/lib/primseg-viewer.js (library)"

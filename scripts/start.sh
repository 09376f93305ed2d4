#!/usr/bin/env bash
# `npm start`: set everything up, build, and serve the web app on localhost with a sample
# model segmented as soon as the page opens.
#   1. scripts/setup.sh         system packages and node_modules (only what is missing)
#   2. scripts/build-native.sh  the native CLI (build/primseg), for shell use next to the page
#   3. scripts/build-web.sh     the wasm module, the web app and the embeddable viewer library
#   4. vite preview             serves web/dist/app on 127.0.0.1:$PRIMSEG_PORT (default 4173)
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
port="${PRIMSEG_PORT:-4173}"

bash scripts/setup.sh
bash scripts/build-native.sh
bash scripts/build-web.sh

printf '\nprimseg web app: open http://localhost:%s/ (a sample is segmented on load;\n' "$port"
printf 'drop your own STL/OBJ/OFF file onto the page). Embedding demo: http://localhost:%s/embed.html\n' "$port"
printf 'Press Ctrl+C to stop the server.\n\n'
exec node_modules/.bin/vite preview --config web/vite.config.js --host 127.0.0.1 --port "$port" --strictPort

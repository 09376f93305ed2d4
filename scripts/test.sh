#!/usr/bin/env bash
# `npm test`: set everything up, build, and run every test suite. Exits non-zero on any failure.
#   1. scripts/setup.sh         system packages and node_modules (only what is missing)
#   2. scripts/build-native.sh  CLI, GoogleTest suite, benchmarks
#   3. ctest                    native tests (tests needing ../shared/data skip when it is absent)
#   4. npm run test:wasm        node tests of the wasm module       (when package.json defines it)
#   5. npm run test:e2e         browser tests in Debian's Chromium  (when package.json defines it)
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
build_dir="${PRIMSEG_BUILD_DIR:-build}"

step() { printf '\n== %s\n' "$*"; }

has_npm_script() {
  node -e 'const s = require("./package.json").scripts || {}; process.exit(s[process.argv[1]] ? 0 : 1)' "$1"
}

step "setup"
bash scripts/setup.sh

step "native build ($build_dir)"
bash scripts/build-native.sh

step "native tests"
ctest --test-dir "$build_dir" --output-on-failure

# Each npm test script builds what it needs first (the wasm module, the web app).
for suite in test:wasm test:e2e; do
  if has_npm_script "$suite"; then
    step "npm run $suite"
    npm run "$suite"
  else
    step "$suite: not defined in package.json, skipped"
  fi
done

step "all tests passed"

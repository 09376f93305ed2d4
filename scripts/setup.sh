#!/usr/bin/env bash
# Installs what primseg needs on a fresh Debian/Ubuntu machine, and nothing that is already there:
# the C++ toolchain and libraries (apt), Emscripten and Chromium (apt), Node.js + npm (apt, only if
# missing), then the npm packages of package.json (only when node_modules is missing or older
# than package-lock.json). Safe to run any number of times.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."

log() { printf 'setup: %s\n' "$*" >&2; }

any_file_exists() {
  local candidate
  for candidate in "$@"; do
    [ -e "$candidate" ] && return 0
  done
  return 1
}

# Debian package -> a check that tells it is present without asking dpkg (tools may come from
# elsewhere, e.g. a Node.js not installed through apt).
package_present() {
  case "$1" in
    cmake) command -v cmake >/dev/null ;;
    g++) command -v g++ >/dev/null ;;
    libeigen3-dev) [ -f /usr/include/eigen3/Eigen/Core ] ;;
    libgtest-dev) [ -f /usr/include/gtest/gtest.h ] && any_file_exists /usr/lib/*/libgtest.a /usr/lib/libgtest.a ;;
    emscripten) command -v em++ >/dev/null ;;
    chromium) command -v chromium >/dev/null || [ -x /usr/bin/chromium ] ;;
    nodejs) command -v node >/dev/null ;;
    npm) command -v npm >/dev/null ;;
    *) dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q 'install ok installed' ;;
  esac
}

required_packages=(cmake g++ libeigen3-dev libgtest-dev emscripten chromium nodejs npm)
missing=()
for package in "${required_packages[@]}"; do
  package_present "$package" || missing+=("$package")
done

if [ "${#missing[@]}" -gt 0 ]; then
  log "installing missing packages: ${missing[*]}"
  sudo_prefix=()
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null; then
      sudo_prefix=(sudo)
    else
      log "not root and no sudo: install these packages yourself: ${missing[*]}"
      exit 1
    fi
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_prefix[@]}" apt-get update
  "${sudo_prefix[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
else
  log "system packages present"
fi

# npm packages: `npm ci` reproduces the lock file exactly; without a lock, `npm install`.
if [ -f package.json ]; then
  if [ -f package-lock.json ]; then
    if [ ! -d node_modules ] || [ package-lock.json -nt node_modules ]; then
      log "npm ci"
      npm ci --no-audit --no-fund
      mkdir -p node_modules && touch node_modules  # newer than the lock: skipped next time
    else
      log "node_modules up to date"
    fi
  elif [ ! -d node_modules ]; then
    log "npm install (no package-lock.json)"
    npm install --no-audit --no-fund
    mkdir -p node_modules
  fi
fi

#!/usr/bin/env bash
# tools/bootstrap.sh [sanitize]
# Installs the Debian packages flyer needs, by name, only when one is missing; with
# "sanitize", also clang and its sanitizer and libFuzzer runtimes (tools/test.sh --sanitize,
# tools/fuzz.sh). Then the test-only tools Debian lacks, from the npm registry at the versions
# tools/npm/package-lock.json pins (the Khronos glTF validator, playwright-core), when missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format
  libode-dev libeigen3-dev nlohmann-json3-dev libcxxopts-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev libavcodec-dev libavformat-dev libavutil-dev libstb-dev
  ffmpeg python3 python3-matplotlib python3-numpy strace chromium
  libopenmpi-dev openmpi-bin
  blender libjs-three
)
# Node.js and npm from Debian unless a Node.js with npm is already there (another packaging).
command -v npm >/dev/null || packages+=(nodejs npm)
if [ "${1:-}" = sanitize ]; then
  packages+=(clang clang-14 libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  echo "bootstrap: apt-get update"
  $sudo apt-get update -qq
  echo "bootstrap: installing ${#missing[@]} packages (minutes on a fresh machine): ${missing[*]}"
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  echo "bootstrap: done"
fi

npm_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/npm"
if [ ! -d "$npm_dir/node_modules/gltf-validator" ] || [ ! -d "$npm_dir/node_modules/playwright-core" ]; then
  echo "bootstrap: npm ci in tools/npm (the glTF validator and playwright-core, for the tests)"
  npm ci --prefix "$npm_dir" --no-audit --no-fund --loglevel=error >/dev/null
fi

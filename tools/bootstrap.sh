#!/usr/bin/env bash
# tools/bootstrap.sh [sanitize]
# Installs the Debian packages flyer needs, by name, only when one is missing; with
# "sanitize", also clang and its sanitizer and libFuzzer runtimes (tools/test.sh --sanitize,
# tools/fuzz.sh).
set -euo pipefail

packages=(
  build-essential cmake pkg-config clang-format
  libode-dev libeigen3-dev nlohmann-json3-dev libcxxopts-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev libavcodec-dev libavformat-dev libavutil-dev libstb-dev
  ffmpeg python3 python3-matplotlib python3-numpy strace chromium
  libopenmpi-dev openmpi-bin
)
if [ "${1:-}" = sanitize ]; then
  packages+=(clang clang-14 libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
echo "bootstrap: apt-get update"
$sudo apt-get update -qq
echo "bootstrap: installing ${#missing[@]} packages (minutes on a fresh machine): ${missing[*]}"
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "bootstrap: done"

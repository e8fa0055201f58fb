#!/usr/bin/env bash
# Installs the Debian packages flyer needs, by name, only when one is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config clang-format
  libode-dev libeigen3-dev nlohmann-json3-dev libcxxopts-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libstb-dev
  ffmpeg python3 python3-matplotlib python3-numpy strace
  libopenmpi-dev openmpi-bin
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

[ ${#missing[@]} -eq 0 ] && exit 0

echo "bootstrap: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null

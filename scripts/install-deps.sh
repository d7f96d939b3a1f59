#!/usr/bin/env bash
# Installs every Debian 12 package vkbtf needs to build, test and run. Idempotent: safe to re-run.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  glslc glslang-tools spirv-tools
  libglfw3-dev libglm-dev libdraco-dev libmeshoptimizer-dev libopenexr-dev libeigen3-dev
  catch2 libstb-dev libcli11-dev nlohmann-json3-dev libqhull-dev libpng-dev zlib1g-dev
  libopenblas-dev
  xvfb xauth
  clang libclang-rt-14-dev llvm clang-format
  python3-dev python3-venv python3-pip
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"

#!/usr/bin/env bash
# The long soak run (not part of CI): vkbtf_soak renders 5000 frames at 1280 x 720 headless with
# the validation layer on, material and mesh switched every 100 frames, and fails on memory growth,
# an unreleased Vulkan allocation, an empty frame or any validation message.
# Usage: scripts/soak.sh [extra vkbtf_soak options, e.g. --frames 1000 --size 256x256]
# The report (JSON) is written to $BUILD_DIR/soak-report.json (default build/); VK_DRIVER_FILES picks the driver as usual.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
if [[ ! -x $BUILD_DIR/samples/vkbtf_soak ]]; then
  GENERATOR=()
  command -v ninja >/dev/null && GENERATOR=(-G Ninja)
  [[ -f $BUILD_DIR/CMakeCache.txt ]] || cmake -S . -B "$BUILD_DIR" "${GENERATOR[@]}" -DVKBTF_WERROR=ON
  cmake --build "$BUILD_DIR" -j "$(nproc)" --target vkbtf_soak
fi
export VKBTF_VALIDATION=${VKBTF_VALIDATION:-1}
time "$BUILD_DIR/samples/vkbtf_soak" --frames 5000 --size 1280x720 --switch-every 100 --json "$BUILD_DIR/soak-report.json" "$@" \
  > /dev/null
echo "soak passed; report in $BUILD_DIR/soak-report.json"

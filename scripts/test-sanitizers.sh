#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer run: a fresh gcc build in build-asan/ with
# VKBTF_SANITIZE=ON (the vkbtf program the CLI tests start is sanitized too), then the tests on
# lavapipe under ctest, any sanitizer report failing its test. Mesa/LLVM/validation-layer leaks at
# exit are suppressed (scripts/lsan-suppressions.txt); the [gpu] tests run in a second pass without
# leak checking (SANITIZE_GPU=0 leaves them out; see docs/reliability.md).
# Prints the build and test times. Usage: scripts/test-sanitizers.sh [extra ctest args]
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
BUILD=${BUILD_DIR:-build-asan}
JOBS=${JOBS:-2}
SANITIZE_GPU=${SANITIZE_GPU:-1}

start=$(date +%s)
rm -rf "$BUILD"
# Line tables only (-g1): the sanitizers' stack traces keep file and line, and the build is about a
# third faster than with full debug information.
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVKBTF_SANITIZE=ON -DVKBTF_WERROR=ON \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" >/dev/null
cmake --build "$BUILD" -j"$JOBS"
built=$(date +%s)

export VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1:detect_odr_violation=0:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$ROOT/scripts/lsan-suppressions.txt:print_suppressions=0

# Catch2 tags are not CTest labels: the names of the [gpu] cases become a regex.
# (Catch2 2.x exits with the number of tests it listed: that is not a failure here.)
gpu_names=$({ "$BUILD"/tests/vkbtf_tests --list-test-names-only "[gpu]" || true; } | sed '/^$/d' |
  sed -e 's/[][\\.^$*+?(){}|]/\\&/g' | paste -sd'|')
gpu_regex="^vkbtf:($gpu_names)\$"
rc=0
set +e
# Pass 1: every test that does not need the GPU, with leak checking.
(cd "$BUILD" && ctest -j"$JOBS" --output-on-failure -E "$gpu_regex" "$@") || rc=1
if [[ $SANITIZE_GPU == 1 ]]; then
  # Pass 2: the [gpu] tests on lavapipe, ASan + UBSan without leak checking: LeakSanitizer reports
  # allocations of the driver stack whose frames lie in libraries unloaded before exit, so they
  # cannot be matched by the suppressions (docs/reliability.md).
  (cd "$BUILD" && ASAN_OPTIONS=${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0} \
    ctest -j"$JOBS" --output-on-failure -R "$gpu_regex" "$@") || rc=1
fi
set -e
end=$(date +%s)
echo "test-sanitizers: build $((built - start)) s, tests $((end - built)) s, total $((end - start)) s (gpu tests: $SANITIZE_GPU), exit $rc"
exit $rc

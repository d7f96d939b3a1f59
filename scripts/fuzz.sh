#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, build-fuzz/), writes a fresh seed corpus with the project's
# own writers, and runs every target for the given time, printing for each the seconds run, the
# executions, the final corpus size and the findings.
# Usage: scripts/fuzz.sh [seconds-per-target] [target...]   (default 60 s, every target)
# Findings (crash-*, leak-*, timeout-*, oom-*) land in build-fuzz/findings/<target>/; exit 1 if any.
# FUZZ_NO_BUILD=1 runs the targets already built (while another build uses build-fuzz/).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET=${1:-60}
shift || true
ALL_TARGETS=(dfmf pvf rgbe folder_names cli png jpeg exr compressed tileset gltf)
TARGETS=("$@")
((${#TARGETS[@]})) || TARGETS=("${ALL_TARGETS[@]}")
BUILD=build-fuzz
JOBS=${JOBS:-2}

if [[ ! -f $BUILD/CMakeCache.txt ]]; then
  CC=clang CXX=clang++ cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DVKBTF_FUZZ=ON -DVKBTF_BUILD_TESTS=OFF -DCMAKE_CXX_FLAGS=-Wno-unknown-warning-option >/dev/null
fi
[[ ${FUZZ_NO_BUILD:-0} == 1 ]] || cmake --build "$BUILD" -j"$JOBS" --target vkbtf_fuzz_seeds $(printf 'fuzz_%s ' "${TARGETS[@]}")

WORK=$(mktemp -d "${TMPDIR:-/tmp}/vkbtf-fuzz-run-XXXXXX")
trap 'rm -rf "$WORK"' EXIT
"$BUILD"/fuzz/vkbtf_fuzz_seeds "$WORK/seeds" >/dev/null
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export TMPDIR="$WORK"

max_len() {
  case $1 in
    dfmf|pvf|png|jpeg|exr|gltf) echo 4096 ;;
    compressed|tileset) echo 16384 ;;
    rgbe) echo 2048 ;;
    *) echo 512 ;;
  esac
}

# Allocations past 1 GiB count as findings (-malloc_limit_mb), as does resident memory past 2 GiB.

failed=0
printf '%-14s %8s %12s %8s %8s %s\n' target seconds executions exec/s corpus result
for t in "${TARGETS[@]}"; do
  findings=$BUILD/findings/$t
  mkdir -p "$findings" "$WORK/corpus/$t"
  log=$BUILD/findings/$t.log
  before=$(find "$findings" -type f | wc -l)
  set +e
  "$BUILD/fuzz/fuzz_$t" "$WORK/corpus/$t" "$WORK/seeds/$t" -max_total_time="$SECONDS_PER_TARGET" \
    -max_len="$(max_len "$t")" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
    -artifact_prefix="$findings/" -print_final_stats=1 >"$log" 2>&1
  rc=$?
  set -e
  # The corpus as libFuzzer last reported it (seeds and new inputs: count/bytes).
  corpus=$(grep -o 'corp: [0-9]*/[0-9]*[a-zA-Z]*' "$log" | tail -n 1 | cut -d' ' -f2 || true)
  found=$(($(find "$findings" -type f | wc -l) - before))
  secs=$(grep -o 'Done [0-9]* runs in [0-9]* second' "$log" | grep -o '[0-9]* second' | grep -o '[0-9]*' || echo "?")
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  speed=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  result=ok
  if ((rc != 0 || found != 0)); then result="FINDING (rc $rc, $found in $findings, see $log)"; failed=1; fi
  printf '%-14s %8s %12s %8s %8s %s\n' "$t" "$secs" "$runs" "$speed" "$corpus" "$result"
done
exit $failed

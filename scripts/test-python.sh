#!/usr/bin/env bash
# The Python module (docs/python.md): a fresh virtual environment, `pip install .` linking the
# engine scripts/build.sh built (installed from build/ into build/python-engine, so only the
# module's own files compile), then the pytest suite checking each call against build/'s `vkbtf`
# command, and the error-vs-C sample (Agg backend). Prints the time of each step. Run after
# scripts/build.sh (scripts/test.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
PYTHON=${PYTHON:-python3}
VENV=$(realpath -m "${VENV:-build-venv}")
ENGINE=$ROOT/build/python-engine
export CMAKE_BUILD_PARALLEL_LEVEL=$(nproc)

start=$(date +%s)
cmake --install build --prefix "$ENGINE" >/dev/null
export CMAKE_ARGS="-DVKBTF_ENGINE_PREFIX=$ENGINE"  # read by scikit-build-core
rm -rf "$VENV"
"$PYTHON" -m venv "$VENV"
"$VENV/bin/pip" install --quiet --disable-pip-version-check ".[test]"
installed=$(date +%s)

export VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
export VKBTF_VALIDATION=1
export VKBTF_CLI=$ROOT/build/samples/vkbtf
export MPLBACKEND=Agg
cd "$ROOT/python/tests"  # the installed package is imported, not the source folder
"$VENV/bin/python" -m pytest -q -p no:cacheprovider .
tested=$(date +%s)
cd "$ROOT"
"$VENV/bin/python" samples/python/plot_error_vs_components.py --out "$VENV/error_vs_components.png"
done=$(date +%s)
echo "test-python: install $((installed - start)) s, pytest $((tested - installed)) s, sample $((done - tested)) s"

#!/usr/bin/env bash
# Regenerates the conformance table of docs/coverage.md and the count in
# README.md from a run of the tests re-expressed from Wine's d3d8 suite
# (Wine_*, on OSMesa and EGL, --gtest_output=json); cmake/conformance_table.cmake
# does the work. The ctest conformance.table_up_to_date fails until the result
# is committed whenever a Wine_* test is added, renamed or removed.
# Usage: scripts/conformance_table.sh [build-dir]   (default build/dev)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/dev}
if [[ ! -f $build/CMakeCache.txt ]]; then
  echo "conformance_table.sh: '$build' is not a configured build directory (cmake -S . -B $build first)" >&2
  exit 2
fi
root=$PWD
build=$(cd "$build" && pwd)
cmake --build "$build" --target d3dx_compat_device_tests d3dx_compat_draw_tests
cd "$build"
cmake -DMODE=update \
      -DDEVICE_TESTS="$build/tests/device/d3dx_compat_device_tests" \
      -DDRAW_TESTS="$build/tests/gl/d3dx_compat_draw_tests" \
      -DDOC="$root/docs/coverage.md" -DREADME="$root/README.md" \
      -P "$root/cmake/conformance_table.cmake"

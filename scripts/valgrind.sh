#!/usr/bin/env bash
# valgrind memcheck over the math and device test executables.
# Builds a plain RelWithDebInfo tree in build/valgrind (g++, no sanitizers),
# then runs each executable under memcheck with --error-exitcode=1, full leak
# checking (definite leaks are errors) and scripts/valgrind.supp (Mesa's own
# allocations only). Exits non-zero on any memcheck error or test failure.
# Usage: scripts/valgrind.sh [--no-build] [--build-dir DIR] [--all]
#   --build-dir build/test --no-build reuses scripts/test.sh's plain pass
#   (same RelWithDebInfo flags) instead of building build/valgrind.
#   The subset (measured, see docs/reliability.md): math_tests entirely;
#   d3dx_compat_device_tests on OSMesa without the 10,000-object loops
#   (DeviceTest.TenThousand*) and DeviceLifetime.* (device create/destroy and
#   OSMesa/EGL interleaving: minutes under valgrind; both run in the ASan pass);
#   d3dx_image_test (the GL-free codec). --all runs those too.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=1
all=0
dir=build/valgrind
while (($#)); do
  case "$1" in
    --no-build) build=0; shift ;;
    --build-dir) dir=${2:?--build-dir needs a directory}; shift 2 ;;
    --all) all=1; shift ;;
    -h|--help) sed -n 2,14p "$0"; exit 0 ;;
    *) echo "valgrind.sh: unknown argument '$1' (usage: scripts/valgrind.sh [--no-build] [--build-dir DIR] [--all])" >&2; exit 2 ;;
  esac
done
command -v valgrind >/dev/null || { echo "valgrind.sh: valgrind not found (apt-get install valgrind)" >&2; exit 2; }
if ((build)); then
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DD3DX_COMPAT_BUILD_BENCH=OFF >/dev/null
  cmake --build "$dir" -j "$(nproc)" --target math_tests d3dx_compat_device_tests d3dx_image_test
fi

device_filter='-DeviceLifetime.*:DeviceTest.TenThousand*'
((all)) && device_filter='*'
runs=(
  "math_tests|$dir/tests/math/math_tests|*"
  "d3dx_compat_device_tests|$dir/tests/device/d3dx_compat_device_tests|$device_filter"
  "d3dx_image_test|$dir/tests/d3dx/d3dx_image_test|*"
)
export D3DX_COMPAT_BACKEND=osmesa
export LP_NUM_THREADS=0   # llvmpipe renders on the calling thread: fewer threads for valgrind to serialise
status=0
summary=()
for r in "${runs[@]}"; do
  IFS='|' read -r name exe filter <<<"$r"
  [[ -x $exe ]] || { echo "valgrind.sh: $exe not built" >&2; exit 2; }
  log=$root/$dir/$name.valgrind.log
  start=$(date +%s)
  set +e
  valgrind --tool=memcheck --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite \
    --show-leak-kinds=definite --num-callers=30 --track-origins=no \
    --suppressions="$root/scripts/valgrind.supp" --log-file="$log" \
    "$exe" --gtest_brief=1 --gtest_filter="$filter" >"$log.stdout" 2>&1
  rc=$?
  set -e
  secs=$(( $(date +%s) - start ))
  tests=$(grep -Eo '\[==========\] [0-9]+ tests' "$log.stdout" | awk '{print $2}' | tail -1)
  errors=$(grep -Eo 'ERROR SUMMARY: [0-9]+' "$log" | awk '{print $3}' | tail -1)
  summary+=("$(printf '%-26s tests %4s  memcheck errors %3s  exit %d  %4d s' "$name" "${tests:-?}" "${errors:-?}" "$rc" "$secs")")
  if ((rc != 0)); then
    status=1
    echo "valgrind.sh: $name failed (exit $rc); memcheck log $log, test output $log.stdout" >&2
    grep -E -A12 '^==[0-9]+== (Invalid|Conditional|Use of|Syscall|Mismatched|[0-9,]+ bytes in)' "$log" | head -60 >&2 || true
    grep -E 'FAILED|Failure' "$log.stdout" | head -10 >&2 || true
  fi
done
echo "== valgrind.sh (memcheck) =="
printf '%s\n' "${summary[@]}"
exit $status

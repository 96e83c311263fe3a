#!/usr/bin/env bash
# The test command: installs missing packages, builds from scratch and runs the
# whole suite twice: a normal RelWithDebInfo build, then one built with
# -fsanitize=address,undefined. Usage: scripts/test.sh [--no-sanitize]
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=1
for a in "$@"; do
  case "$a" in
    --no-sanitize) sanitize=0 ;;
    *) echo "test.sh: unknown argument '$a' (usage: scripts/test.sh [--no-sanitize])" >&2; exit 2 ;;
  esac
done
scripts/deps.sh
jobs=$(nproc)

run_suite() {  # <build dir> <extra cmake args...>
  local dir=$1; shift
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@"
  cmake --build "$dir" -j "$jobs"
  ctest --test-dir "$dir" --output-on-failure -j "$jobs" --timeout 900
}

echo "== test.sh: pass 1/2: RelWithDebInfo ==" >&2
run_suite build/test
if ((sanitize)); then
  echo "== test.sh: pass 2/2: -fsanitize=address,undefined ==" >&2
  # Mesa's llvmpipe JIT and dlopen'ed drivers keep allocations alive at exit;
  # scripts/lsan.supp lists only those.
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  run_suite build/asan -DD3DX_COMPAT_SANITIZE=address,undefined -DD3DX_COMPAT_BUILD_BENCH=OFF
fi

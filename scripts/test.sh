#!/usr/bin/env bash
# The test command: installs missing packages, builds from scratch and runs the
# whole suite twice: a normal RelWithDebInfo build, then one built with
# -fsanitize=address,undefined; then valgrind memcheck over the math/device
# tests of the first build, and the libFuzzer targets (clang build): committed
# regression inputs and seeds replayed, then N seconds of fuzzing per target
# (default 60; --fuzz-seconds 0 replays only). The fuzz run
# writes new inputs to a temporary directory, never to the tree; only a real
# finding (crash, UB, leak, hang > 30 s, > 4 GiB) fails it (scripts/fuzz.sh).
# Usage: scripts/test.sh [--no-sanitize] [--fuzz-seconds N]
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=1
fuzz_seconds=60
usage="usage: scripts/test.sh [--no-sanitize] [--fuzz-seconds N]"
while (($#)); do
  case "$1" in
    --no-sanitize) sanitize=0; shift ;;
    --fuzz-seconds) fuzz_seconds=${2:-}; shift $(($# >= 2 ? 2 : 1)) ;;
    *) echo "test.sh: unknown argument '$1' ($usage)" >&2; exit 2 ;;
  esac
done
[[ $fuzz_seconds =~ ^[0-9]+$ ]] || { echo "test.sh: --fuzz-seconds wants a whole number ($usage)" >&2; exit 2; }
scripts/deps.sh
jobs=$(nproc)

run_suite() {  # <build dir> <extra cmake args...>
  local dir=$1; shift
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@"
  cmake --build "$dir" -j "$jobs"
  ctest --test-dir "$dir" --output-on-failure -j "$jobs" --timeout 900
}

echo "== test.sh: pass 1: RelWithDebInfo ==" >&2
run_suite build/test
if ((sanitize)); then
  echo "== test.sh: pass 2: -fsanitize=address,undefined ==" >&2
  # Mesa's llvmpipe JIT and dlopen'ed drivers keep allocations alive at exit;
  # scripts/lsan.supp lists only those.
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # The 10,000-device loop (tests/device/lifetime_test.cpp) creates a GL context
  # per device: 200 take 24 s under ASan, so this pass runs 1,000 (pass 1 all 10,000).
  export D3DX_COMPAT_DEVICE_LOOP=1000
  run_suite build/asan -DD3DX_COMPAT_SANITIZE=address,undefined -DD3DX_COMPAT_BUILD_BENCH=OFF
fi

echo "== test.sh: pass 3: valgrind memcheck (math, device, image tests of pass 1) ==" >&2
scripts/valgrind.sh --no-build --build-dir build/test
if ((sanitize)); then
  echo "== test.sh: pass 4: libFuzzer targets (replay + ${fuzz_seconds} s each) ==" >&2
  scripts/fuzz.sh --seconds "$fuzz_seconds"
fi

#!/usr/bin/env bash
# Fuzzing: builds tests/fuzz (a separate CMake project, clang 14,
# -fsanitize=fuzzer,address,undefined) in build/fuzz, replays every committed
# regression input (tests/fuzz/regressions/<target>/) and seed
# (tests/fuzz/corpus/<target>/), then runs each libFuzzer target for a bounded
# time. Prints executions, executions/s and findings per target; exits non-zero
# on any crash, UB, leak, timeout or out-of-memory - and only then: the run is
# bounded (-max_total_time), each input gets 30 s (-timeout; in 5-minute runs
# no input took 1 s) and the process 4 GiB (-rss_limit_mb; 5-minute runs peaked
# at 0.45 GiB; the CI box has 24 GiB).
# Usage: scripts/fuzz.sh [--seconds N] [--no-build] [--keep-corpus] [--build-dir DIR] [target...]
#   default: 60 s per target, all targets; --seconds 0 replays only. The inputs a
#   run adds go to a temporary directory, removed afterwards (the committed
#   corpus and the tree are never written); --keep-corpus keeps them in
#   build/fuzz/corpus/<target>/ and starts from there next time. New findings
#   are written to build/fuzz/artifacts/<target>/ (commit each one, minimised,
#   to tests/fuzz/regressions/<target>/ with the fix). --build-dir: another
#   build directory than build/fuzz (relative to the repository root).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
seconds=60
build=1
keep_corpus=0
dir=build/fuzz
targets=()
all_targets=(fuzz_math fuzz_mirror_setup fuzz_obj_loader fuzz_image_file fuzz_device_calls fuzz_surface_rects fuzz_xfile fuzz_x_scene)
while (($#)); do
  case "$1" in
    --seconds) seconds=${2:?--seconds needs a number}; shift 2 ;;
    --seconds=*) seconds=${1#--seconds=}; shift ;;
    --no-build) build=0; shift ;;
    --keep-corpus) keep_corpus=1; shift ;;
    --build-dir) dir=${2:?--build-dir needs a directory}; shift 2 ;;
    -h|--help) sed -n 2,18p "$0"; exit 0 ;;
    fuzz_*) targets+=("$1"); shift ;;
    *) echo "fuzz.sh: unknown argument '$1' (usage: scripts/fuzz.sh [--seconds N] [--no-build] [--keep-corpus] [--build-dir DIR] [target...])" >&2; exit 2 ;;
  esac
done
((${#targets[@]})) || targets=("${all_targets[@]}")
[[ $seconds =~ ^[0-9]+$ ]] || { echo "fuzz.sh: --seconds wants a whole number" >&2; exit 2; }

if ((build)); then
  command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (apt-get install clang libclang-rt-14-dev)" >&2; exit 2; }
  cmake -S tests/fuzz -B "$dir" -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ >/dev/null
  cmake --build "$dir" -j "$(nproc)" --target "${targets[@]}"
fi

# Mesa keeps its own allocations until exit (scripts/lsan.supp lists only those).
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=0
export LSAN_OPTIONS=suppressions=$root/scripts/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export D3DX_COMPAT_BACKEND=osmesa

status=0
summary=()
tmp_root=$(mktemp -d "${TMPDIR:-/tmp}/d3dx-fuzz.XXXXXX")
trap 'rm -rf "$tmp_root"' EXIT
for t in "${targets[@]}"; do
  exe=$root/$dir/$t
  [[ -x $exe ]] || { echo "fuzz.sh: $exe not built" >&2; exit 2; }
  seeds=$root/tests/fuzz/corpus/$t
  regressions=$root/tests/fuzz/regressions/$t
  if ((keep_corpus)); then work=$root/$dir/corpus/$t; else work=$tmp_root/$t; fi
  artifacts=$root/$dir/artifacts/$t
  log=$root/$dir/$t.log
  mkdir -p "$work" "$artifacts"
  rm -f "$artifacts"/*

  # 1. Regression inputs and seeds must pass as they are.
  replay=()
  [[ -d $regressions ]] && replay+=("$regressions"/*)
  [[ -d $seeds ]] && replay+=("$seeds"/*)
  replayed=0
  if ((${#replay[@]})); then
    if ! (cd "$artifacts" && "$exe" -runs=1 "${replay[@]}" >"$log.replay" 2>&1); then
      echo "fuzz.sh: $t: a committed regression/seed input fails, see $log.replay" >&2
      tail -30 "$log.replay" >&2
      summary+=("$(printf '%-18s replay FAILED' "$t")")
      status=1
      continue
    fi
    replayed=${#replay[@]}
  fi

  # 2. Bounded fuzzing.
  execs=0; rate=0; findings=0
  if ((seconds > 0)); then
    set +e
    # New inputs go to $work (the first corpus directory); the seeds are only read.
    (cd "$artifacts" && "$exe" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 -print_final_stats=1 \
       -artifact_prefix="$artifacts/" "$work" "$seeds" >"$log" 2>&1)
    rc=$?
    set -e
    execs=$(grep -m1 'stat::number_of_executed_units' "$log" | awk '{print $2}' || true)
    execs=${execs:-0}
    rate=$(grep -m1 'stat::average_exec_per_sec' "$log" | awk '{print $2}' || true)
    rate=${rate:-0}
    findings=$(find "$artifacts" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
    if ((rc != 0 || findings != 0)); then
      status=1
      echo "fuzz.sh: $t: exit $rc, findings in $artifacts (log $log):" >&2
      grep -E 'ERROR|check failed|runtime error|SUMMARY' "$log" | head -10 >&2 || true
      ((findings)) || findings=1
    fi
  fi
  summary+=("$(printf '%-18s replayed %4d  executions %10s  exec/s %6s  findings %d' "$t" "$replayed" "$execs" "$rate" "$findings")")
done

echo "== fuzz.sh: ${seconds} s per target =="
printf '%s\n' "${summary[@]}"
exit $status

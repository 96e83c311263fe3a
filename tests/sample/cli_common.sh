# cli_common.sh - what the vcp_mirror command-line test scripts share; sourced
# after they set exe and case. Gives $d (a temporary directory removed on exit,
# where a run's stdout/stderr go as $d/out and $d/err), skip_if_no_drawing
# (exit 77, ctest's SKIP_RETURN_CODE, when the device cannot draw) and fail
# (prints the reason and both outputs, exit 1).
d=$(mktemp -d) || exit 1
trap 'rm -rf "$d"' EXIT
skip_if_no_drawing() {
  if grep -q -e "fixed-function drawing unavailable" -e "CreateDevice failed" "$d/err"; then
    echo "skipped: $(head -1 "$d/err")"; exit 77
  fi
}
fail() { echo "FAIL: $*"; echo "--- stdout"; cat "$d/out" 2>/dev/null; echo "--- stderr"; cat "$d/err" 2>/dev/null; exit 1; }

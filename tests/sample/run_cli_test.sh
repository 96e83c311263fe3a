#!/bin/sh
# run_cli_test.sh EXE CASE - one vcp_mirror command-line check (ctest, label sample).
# Exit 77 (ctest SKIP_RETURN_CODE) when the device cannot draw yet (issue 4).
exe=$1; case=$2; data=$(dirname "$0")/data
d=$(mktemp -d) || exit 1
trap 'rm -rf "$d"' EXIT
skip_if_no_drawing() {
  if grep -q -e "fixed-function drawing, issue 4" -e "CreateDevice failed" "$d/err"; then
    echo "skipped: $(head -1 "$d/err")"; exit 77
  fi
}
fail() { echo "FAIL: $*"; echo "--- stdout"; cat "$d/out"; echo "--- stderr"; cat "$d/err"; exit 1; }
case $case in
help)
  "$exe" --help >"$d/out" 2>"$d/err" || fail "--help exit $?"
  grep -q -e "--rt-size N|auto" "$d/out" || fail "usage text" ;;
bad_args)
  for a in "--bogus" "--size 0x10" "--size 64" "--fov abc" "--fov 0" "--rt-size 0" "--rt-size big" \
           "--method foo" "--rotation sideways" "--eye 1,2" "--eye 1,2,3,4" "--up 0,0,0" "--backend dx" \
           "--frames 3" "--out-dir x" "--eye" "--eye 0,1,2 --at 0,1,2"; do
    # shellcheck disable=SC2086
    "$exe" $a --out "$d/x.png" >"$d/out" 2>"$d/err"; rc=$?
    [ $rc -eq 2 ] || fail "'$a' exit $rc (want 2)"
    grep -q "^usage: vcp_mirror" "$d/err" || fail "'$a': no usage on stderr"
    [ ! -e "$d/x.png" ] || fail "'$a' wrote a file"
  done ;;
missing_scene)
  "$exe" --scene "$d/none.obj" --out "$d/x.png" >"$d/out" 2>"$d/err"; rc=$?
  [ $rc -eq 1 ] || fail "exit $rc (want 1)"; grep -q "none.obj" "$d/err" || fail "message names the file"
  [ ! -e "$d/x.png" ] || fail "wrote a file" ;;
no_mirror)
  "$exe" --scene "$data/no_mirror.obj" --out "$d/x.png" >"$d/out" 2>"$d/err"; rc=$?
  [ $rc -eq 1 ] || fail "exit $rc (want 1)"; grep -q "mirror" "$d/err" || fail "message names the mirror"
  [ ! -e "$d/x.png" ] || fail "wrote a file" ;;
bent_mirror)
  "$exe" --scene "$data/bent_mirror.obj" --out "$d/x.png" >"$d/out" 2>"$d/err"; rc=$?
  [ $rc -eq 1 ] || fail "exit $rc (want 1)"; grep -q "not planar" "$d/err" || fail "message says not planar"
  [ ! -e "$d/x.png" ] || fail "wrote a file" ;;
one_frame)
  "$exe" --size 160x120 --out "$d/one.png" >"$d/out" 2>"$d/err"; rc=$?
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "exit $rc"
  [ -s "$d/one.png" ] || fail "no PNG"; [ "$(ls "$d" | grep -c tmp)" -eq 0 ] || fail "temp file left"
  grep -q "frame .* ms, reflection .* ms, texture [0-9]*x[0-9]*, mirror [0-9.]* px, ok" "$d/out" || fail "per-frame line" ;;
reference)
  "$exe" --size 160x120 --method reference --rt-size 128 --out "$d/r.png" >"$d/out" 2>"$d/err"; rc=$?
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "exit $rc"; [ -s "$d/r.png" ] || fail "no PNG" ;;
obj_scene)
  "$exe" --size 160x120 --scene "$data/small_room.obj" --out "$d/o.png" --metrics >"$d/out" 2>"$d/err"; rc=$?
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "exit $rc"; [ -s "$d/o.png" ] || fail "no PNG"
  grep -q "metrics vcp-vs-reference: mirror_pixels=[1-9]" "$d/out" || fail "metrics line" ;;
frames)
  "$exe" --size 160x120 --frames 3 --out-dir "$d/fly" >"$d/out" 2>"$d/err"; rc=$?
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "exit $rc"
  [ "$(ls "$d/fly" | grep -c '^frame_000[0-2].png$')" -eq 3 ] || fail "3 frames"
  [ "$(grep -c '^frame [0-2] vcp: frame' "$d/out")" -eq 3 ] || fail "3 per-frame lines" ;;
compare)
  "$exe" --size 160x120 --compare "$d/c.png" >"$d/out" 2>"$d/err"; rc=$?
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "exit $rc"; [ -s "$d/c.png" ] || fail "no PNG"
  grep -q "metrics vcp-vs-reference" "$d/out" || fail "metrics line" ;;
floor_mirror)
  "$exe" --size 160x120 --scene :floor-mirror --out "$d/f.png" >"$d/out" 2>"$d/err"; rc=$?
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "exit $rc"; grep -q ", ok" "$d/out" || fail "reflection drawn" ;;
egl)
  "$exe" --size 160x120 --backend egl --out "$d/e.png" >"$d/out" 2>"$d/err"; rc=$?
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "exit $rc"; [ -s "$d/e.png" ] || fail "no PNG" ;;
behind)
  "$exe" --size 160x120 --eye 0,1.5,7 --at 0,1.25,5.2 --out "$d/b.png" >"$d/out" 2>"$d/err"; rc=$?
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "exit $rc"
  grep -q "skipped: camera behind the mirror" "$d/out" || fail "says skipped" ;;
*) echo "unknown case $case"; exit 1 ;;
esac
echo "ok: $case"

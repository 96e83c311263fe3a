#!/bin/sh
# run_cli_test.sh EXE CASE - one vcp_mirror command-line check (ctest, label sample).
# Exit 77 (ctest SKIP_RETURN_CODE) when the device cannot draw.
exe=$1; case=$2; data=$(dirname "$0")/data
. "$(dirname "$0")/cli_common.sh"
# Output safety: every way vcp_mirror writes a PNG (--out new / over an
# existing file, --compare, --frames into an existing --out-dir and into one it
# must create) into directory $1, where writing fails with errno text $2; $3 is a
# command prefix (e.g. the file-size limit). Each must exit 1 with a message naming
# the path and the errno text, create no file (no temporary either) and leave the
# existing files byte-identical. keep.png and frame_0000.png exist in $1 beforehand.
refused_everywhere() {
  od=$1; why=$2; pre=$3
  cp "$od/keep.png" "$d/keep.orig"; before=$(ls -a "$od" | tr '\n' ' ')
  for args in "--out $od/keep.png" "--out $od/new.png" "--compare $od/keep.png" "--compare $od/new.png" \
              "--frames 2 --out-dir $od" "--frames 1 --out-dir $od/sub"; do
    # shellcheck disable=SC2086
    $pre "$exe" --size 320x240 $args >"$d/out" 2>"$d/err"; rc=$?
    skip_if_no_drawing
    [ $rc -eq 1 ] || fail "'$args' exit $rc (want 1)"
    target=${args##* }; case $args in --frames\ 2*) target=$od/frame_0000.png ;; esac
    grep -q -F "$target" "$d/err" || fail "'$args': message does not name $target"
    grep -q -F "$why" "$d/err" || fail "'$args': message does not say '$why'"
    # A --out-dir it created may stay (empty); no file may.
    if [ -d "$od/sub" ]; then rmdir "$od/sub" || fail "'$args' left files in $od/sub: $(ls -a "$od/sub")"; fi
    [ "$(ls -a "$od" | tr '\n' ' ')" = "$before" ] || fail "'$args' left a file: $(ls -a "$od")"
    cmp -s "$od/keep.png" "$d/keep.orig" || fail "'$args' changed keep.png"
    cmp -s "$od/frame_0000.png" "$d/keep.orig" || fail "'$args' changed frame_0000.png"
  done
}
# A control render without restrictions: the PNG these cases write, and its size.
control_png() {
  "$exe" --size 320x240 --out "$d/control.png" >"$d/out" 2>"$d/err"; rc=$?
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "control render exit $rc"
  size=$(wc -c <"$d/control.png")
}
# mount_tmpfs DIR OPTIONS: as root only; exit 77 (skip) with the reason otherwise.
mount_tmpfs() {
  mkdir -p "$1"
  if ! mount -t tmpfs -o "$2" tmpfs "$1" 2>"$d/mount.err"; then
    echo "skipped: cannot mount a tmpfs ($(id -un), $(cat "$d/mount.err")); output_fsize covers a failed write without mounting"
    exit 77
  fi
  trap "umount -l '$1' 2>/dev/null; rm -rf '$d'" EXIT
}
case $case in
help)
  "$exe" --help >"$d/out" 2>"$d/err" || fail "--help exit $?"
  grep -q -e "--rt-size N|auto" "$d/out" || fail "usage text"
  grep -q -e "--frustum screen|fitted" "$d/out" || fail "usage text (--frustum)" ;;
bad_args)
  for a in "--bogus" "--size 0x10" "--size 64" "--fov abc" "--fov 0" "--rt-size 0" "--rt-size big" \
           "--method foo" "--rotation sideways" "--eye 1,2" "--eye 1,2,3,4" "--up 0,0,0" "--backend dx" \
           "--frames 3" "--out-dir x" "--eye" "--eye 0,1,2 --at 0,1,2" "--reflection-culling yes" \
           "--reflection-culling" "--reflection-msaa 4" "--reflection-msaa 3x" "--reflection-depth d24" \
           "--reflection-depth" "--no-mirror --metrics" "--frustum" "--frustum fit" \
           "--frustum screen --rt-size 256" "--rt-size 256 --frustum screen" \
           "--mirror-depth 9" "--mirror-depth -1" "--mirror-depth two" "--mirror-depth 1.5" "--mirror-depth" \
           "--mirror-depth ''"; do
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
  grep -q "frame .* ms, reflection .* ms, [1-9][0-9]* draws, texture [0-9]*x[0-9]*, mirror [0-9.]* px, ok" "$d/out" || fail "per-frame line" ;;
spaced_path)
  # Arguments reach WinMain through lpCmdLine: one with a space (quoted by the
  # framework's main(), split back by D3DXCompatSplitCommandLine) stays one
  # argument, and --opt=value is the same as --opt value. Mutation: splitting
  # lpCmdLine at every blank -> "not expected: .../with" and exit 2.
  "$exe" --size 160x120 --eye=0,1.7,-3 --out "$d/with space.png" >"$d/out" 2>"$d/err"; rc=$?
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "exit $rc"
  [ -s "$d/with space.png" ] || fail "no PNG at '$d/with space.png'"
  grep -q -F "wrote $d/with space.png" "$d/out" || fail "'wrote' line" ;;
knobs)
  # Culling on (default) draws fewer meshes into the reflection than off at the default view.
  "$exe" --size 160x120 --out "$d/on.png" >"$d/out" 2>"$d/err"; rc=$?
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "exit $rc"
  on=$(sed -n 's/.*ms, \([0-9]*\) draws,.*/\1/p' "$d/out")
  "$exe" --size 160x120 --reflection-culling off --reflection-depth d32f-reversed --reflection-msaa off \
    --out "$d/off.png" >"$d/out" 2>"$d/err"; rc=$?
  [ $rc -eq 0 ] || fail "exit $rc"; grep -q ", ok" "$d/out" || fail "reflection drawn"
  off=$(sed -n 's/.*ms, \([0-9]*\) draws,.*/\1/p' "$d/out")
  [ -n "$on" ] && [ -n "$off" ] && [ "$on" -lt "$off" ] || fail "draws with culling '$on', without '$off'" ;;
no_mirror_flag)
  "$exe" --size 160x120 --no-mirror --out "$d/n.png" >"$d/out" 2>"$d/err"; rc=$?
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "exit $rc"; [ -s "$d/n.png" ] || fail "no PNG"
  grep -q "reflection 0.00 ms, 0 draws, texture none, .*no mirror (scene only)" "$d/out" || fail "per-frame line" ;;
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
output_fsize)
  # RLIMIT_FSIZE below the PNG's size with SIGXFSZ ignored: write(2) fails with EFBIG.
  control_png; [ "$size" -gt 2048 ] || fail "control PNG only $size bytes (the 1 KiB limit would not bite)"
  od=$d/f; mkdir "$od"; cp "$d/control.png" "$od/keep.png"; cp "$d/control.png" "$od/frame_0000.png"
  cat >"$d/limited" <<'LIM'
#!/bin/sh
trap '' XFSZ
ulimit -f 2
MESA_SHADER_CACHE_DISABLE=true exec "$@"
LIM
  refused_everywhere "$od" "File too large" "sh $d/limited" ;;
output_readonly)
  # A read-only tmpfs (root ignores directory permissions, not a read-only mount).
  control_png; od=$d/ro; mount_tmpfs "$od" size=1m
  cp "$d/control.png" "$od/keep.png"; cp "$d/control.png" "$od/frame_0000.png"
  mount -o remount,ro "$od" || fail "remount read-only"
  refused_everywhere "$od" "Read-only file system" "" ;;
output_full)
  # A 16 KiB tmpfs, 8 KiB of it taken by the existing files: the PNG's temporary
  # file is created, its write runs out of space part-way (ENOSPC).
  control_png; [ "$size" -gt 16384 ] || fail "control PNG only $size bytes (fits the 16 KiB tmpfs)"
  od=$d/full; mount_tmpfs "$od" size=16k
  head -c 3000 "$d/control.png" >"$od/keep.png"; cp "$od/keep.png" "$od/frame_0000.png"
  refused_everywhere "$od" "No space left on device" "" ;;
*) echo "unknown case $case"; exit 1 ;;
esac
echo "ok: $case"

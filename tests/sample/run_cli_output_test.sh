#!/bin/sh
# run_cli_output_test.sh EXE CASE - hostile output targets for
# vcp_mirror (out_*, frames_*) and stability_study (study_*). ctest, label sample.
# Exit 77 (ctest SKIP_RETURN_CODE) when the device cannot draw, or for the
# root-only cases (mknod, mount) when not root, with the reason printed.
#  - out_fifo / out_devnode: --out onto a FIFO / our own character device node
#    (mknod in a temporary directory, root) exits 1 naming the path and "not a
#    regular file"; the node stays what it was. Mutation: drop the S_ISREG check
#    in write_file_atomic -> it becomes a regular PNG file.
#  - out_symlink / out_mode: --out through a symlink writes the PNG into the
#    link's target (the link stays), an existing 0600 file stays 0600.
#    Mutation: rename onto the link / drop the fchmod -> fails.
#  - frames_partial_dir: frame_0002.png is a directory: exit 1 naming it, and
#    nothing written: frame_0000.png (existing) byte-identical, no frame_0001.png,
#    no staging directory left. Mutation: the old loop that saved straight into
#    --out-dir -> frames 0 and 1 were written before frame 2 failed.
#  - frames_partial_full (root: a tmpfs): space for frames 0 and 1 only; frame 2
#    fails with ENOSPC after 0 and 1 were staged: same checks; into a --out-dir
#    it must create, the directory is removed again.
#  - frames_keep_mode: a successful run replaces an existing 0600 frame_0000.png
#    keeping 0600, leaves no staging directory.
#  - study_targets: stability_study --out onto a FIFO exits 1 and leaves it; through
#    a symlink it writes the target and keeps its 0600 mode. Mutation: its old
#    fopen(out.tmp) + rename writer -> the FIFO / link is replaced, mode 0644.
exe=$1; case=$2
. "$(dirname "$0")/cli_common.sh"
need_root() {
  if [ "$(id -u)" -ne 0 ]; then echo "skipped: $1 needs root (running as $(id -un))"; exit 77; fi
}
mode_of() { stat -c %a "$1"; }
listing() { ls -a "$1" | tr '\n' ' '; }
is_png() { [ "$(head -c 4 "$1" | od -An -c | tr -d ' ')" = "211PNG" ]; }
# refused ARGS PATH: vcp_mirror ARGS exits 1 with a message naming PATH and "not a regular file".
refused() {
  # shellcheck disable=SC2086
  "$exe" --size 160x120 $1 >"$d/out" 2>"$d/err"; rc=$?
  skip_if_no_drawing
  [ $rc -eq 1 ] || fail "'$1' exit $rc (want 1)"
  grep -q -F "$2" "$d/err" || fail "'$1': message does not name $2"
  grep -q -F "not a regular file" "$d/err" || fail "'$1': message does not say 'not a regular file'"
}
# frames_refused OD N PATH WHY: --frames N --out-dir OD exits 1 naming PATH and
# WHY; OD's listing and its frame_0000.png are unchanged.
frames_refused() {
  od=$1; before=$(listing "$od"); cp "$od/frame_0000.png" "$d/frame0.orig"
  "$exe" --size 160x120 --frames "$2" --out-dir "$od" >"$d/out" 2>"$d/err"; rc=$?
  skip_if_no_drawing
  [ $rc -eq 1 ] || fail "--frames $2 exit $rc (want 1)"
  grep -q -F "$3" "$d/err" || fail "message does not name $3"
  grep -q -F "$4" "$d/err" || fail "message does not say '$4'"
  [ "$(listing "$od")" = "$before" ] || fail "left or removed files: $(listing "$od") (was $before)"
  cmp -s "$od/frame_0000.png" "$d/frame0.orig" || fail "frame_0000.png changed"
}
case $case in
out_fifo)
  mkfifo "$d/pipe.png" || fail "mkfifo"
  refused "--out $d/pipe.png" "$d/pipe.png"
  [ -p "$d/pipe.png" ] || fail "the FIFO was replaced"
  [ "$(listing "$d")" = ". .. err out pipe.png " ] || fail "left files: $(listing "$d")" ;;
out_devnode)
  need_root "mknod"
  mknod "$d/null" c 1 3 2>"$d/err" || { echo "skipped: mknod refused: $(cat "$d/err")"; exit 77; }
  refused "--out $d/null" "$d/null"
  [ -c "$d/null" ] || fail "the device node was replaced"
  [ "$(stat -c %t:%T "$d/null")" = "1:3" ] || fail "the device node changed"
  ln -s null "$d/to_null"
  refused "--out $d/to_null" "$d/to_null"
  [ -L "$d/to_null" ] && [ -c "$d/null" ] || fail "the link or the node was replaced" ;;
out_symlink)
  mkdir "$d/real"; echo old >"$d/real/target.png"; ln -s real/target.png "$d/link.png"
  "$exe" --size 160x120 --out "$d/link.png" >"$d/out" 2>"$d/err"; rc=$?
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "exit $rc"
  [ -L "$d/link.png" ] || fail "the symlink was replaced by a file"
  is_png "$d/real/target.png" || fail "the link's target is not the PNG"
  [ "$(listing "$d/real")" = ". .. target.png " ] || fail "left files beside the target: $(listing "$d/real")" ;;
out_mode)
  echo old >"$d/keep.png"; chmod 0600 "$d/keep.png"
  "$exe" --size 160x120 --out "$d/keep.png" >"$d/out" 2>"$d/err"; rc=$?
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "exit $rc"
  is_png "$d/keep.png" || fail "not replaced by the PNG"
  [ "$(mode_of "$d/keep.png")" = 600 ] || fail "mode $(mode_of "$d/keep.png") (want 600)" ;;
frames_partial_dir)
  od=$d/fly; mkdir "$od"; echo "an older frame" >"$od/frame_0000.png"; mkdir "$od/frame_0002.png"
  frames_refused "$od" 3 "$od/frame_0002.png" "not a regular file" ;;
frames_partial_full)
  need_root "mounting a tmpfs"
  # The sizes of the three frames from a free run, then a tmpfs with room for
  # the first two (and the old frame) only.
  "$exe" --size 160x120 --frames 3 --out-dir "$d/free" >"$d/out" 2>"$d/err"; rc=$?
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "control run exit $rc"
  pages() { echo $(( ($(wc -c <"$1") + 4095) / 4096 )); }
  p0=$(pages "$d/free/frame_0000.png"); p1=$(pages "$d/free/frame_0001.png"); p2=$(pages "$d/free/frame_0002.png")
  [ "$p2" -ge 2 ] || fail "frame 2 is only $p2 page(s)"
  od=$d/full; mkdir "$od"
  if ! mount -t tmpfs -o "size=$(( (p0 + p1 + 1 + 1) * 4 ))k" tmpfs "$od" 2>"$d/mount.err"; then
    echo "skipped: cannot mount a tmpfs ($(cat "$d/mount.err")); frames_partial_dir covers the rollback without it"
    exit 77
  fi
  trap "umount -l '$od' 2>/dev/null; rm -rf '$d'" EXIT
  echo "an older frame" >"$od/frame_0000.png"
  frames_refused "$od" 3 "$od/frame_0002.png" "No space left on device"
  # Into a --out-dir it creates: removed again.
  "$exe" --size 160x120 --frames 3 --out-dir "$od/sub" >"$d/out" 2>"$d/err"; rc=$?
  [ $rc -eq 1 ] || fail "--out-dir sub: exit $rc (want 1)"
  grep -q -F "$od/sub/frame_0002.png" "$d/err" || fail "--out-dir sub: message does not name frame_0002.png"
  [ ! -e "$od/sub" ] || fail "--out-dir sub: left $(ls -a "$od/sub")" ;;
frames_keep_mode)
  od=$d/fly; mkdir "$od"; echo "an older frame" >"$od/frame_0000.png"; chmod 0600 "$od/frame_0000.png"
  "$exe" --size 160x120 --frames 2 --out-dir "$od" >"$d/out" 2>"$d/err"; rc=$?
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "exit $rc"
  [ "$(listing "$od")" = ". .. frame_0000.png frame_0001.png " ] || fail "files: $(listing "$od")"
  is_png "$od/frame_0000.png" && is_png "$od/frame_0001.png" || fail "frames are not PNGs"
  [ "$(mode_of "$od/frame_0000.png")" = 600 ] || fail "mode $(mode_of "$od/frame_0000.png") (want 600)" ;;
study_targets)
  mkfifo "$d/pipe.md" || fail "mkfifo"
  "$exe" --out "$d/pipe.md" >"$d/out" 2>"$d/err"; rc=$?
  [ $rc -eq 1 ] || fail "FIFO: exit $rc (want 1)"
  grep -q -F "$d/pipe.md" "$d/err" && grep -q "not a regular file" "$d/err" || fail "FIFO: message"
  [ -p "$d/pipe.md" ] || fail "the FIFO was replaced"
  mkdir "$d/real"; echo old >"$d/real/s.md"; chmod 0600 "$d/real/s.md"; ln -s real/s.md "$d/link.md"
  "$exe" --out "$d/link.md" >"$d/out" 2>"$d/err"; rc=$?
  [ $rc -eq 0 ] || fail "symlink: exit $rc"
  [ -L "$d/link.md" ] || fail "the symlink was replaced by a file"
  grep -q '^# Numerical stability' "$d/real/s.md" || fail "the link's target was not written"
  [ "$(mode_of "$d/real/s.md")" = 600 ] || fail "mode $(mode_of "$d/real/s.md") (want 600)"
  [ "$(listing "$d/real")" = ". .. s.md " ] || fail "left files: $(listing "$d/real")"
  [ "$(listing "$d")" = ". .. err link.md out pipe.md real " ] || fail "left files: $(listing "$d")" ;;
*) echo "unknown case $case"; exit 1 ;;
esac
echo "ok: $case"

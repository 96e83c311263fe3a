#!/bin/sh
# run_cli_scene_test.sh EXE CASE - vcp_mirror's scene input and camera options
# under hostile input (ctest, label sample). Scene problems: exit 1, a
# message naming the file (and line), no picture; bad options: exit 2 + usage.
# Every run is under `timeout 60` (exit 124 = it hung: a failure, never a wait).
# Exit 77 (ctest SKIP_RETURN_CODE) when a case must draw and the device cannot.
exe=$1; case=$2; data=$(dirname "$0")/data
. "$(dirname "$0")/cli_common.sh"
run() { timeout 60 "$exe" --size 160x120 "$@" >"$d/out" 2>"$d/err"; rc=$?; [ $rc -ne 124 ] || fail "'$*' hung (timeout 60)"; }
# scene_refused FILE TEXT...: --scene FILE exits 1 naming FILE, says every TEXT, writes nothing.
scene_refused() {
  file=$1; shift
  run --scene "$file" --out "$d/x.png"
  [ $rc -eq 1 ] || fail "--scene $file: exit $rc (want 1)"
  grep -q -F -- "$file" "$d/err" || fail "--scene $file: message does not name the file"
  for text in "$@"; do grep -q -F -- "$text" "$d/err" || fail "--scene $file: message does not say '$text'"; done
  ! grep -q "^usage:" "$d/err" || fail "--scene $file: usage printed for a scene problem"
  [ ! -e "$d/x.png" ] || fail "--scene $file wrote a picture"
}
# A floor and a mirror (object "mirror", face vertices 5..): obj FILE MIRROR_VERTICES MIRROR_FACE [HEADER]
obj() {
  { [ -z "$4" ] || printf '%s\n' "$4"
    printf 'v -2 0 -2\nv 2 0 -2\nv 2 0 2\nv -2 0 2\no floor\nf 1 4 3 2\no mirror\n'
    printf '%s' "$2"; printf '%s\n' "$3"; } >"$1"
}
upright='v 1 0 2
v -1 0 2
v -1 2 2
v 1 2 2
'
case $case in
not_regular)
  # /dev/zero used to be read without end (~100 MB/s), a FIFO to block in open.
  scene_refused /dev/zero "not a regular file (a character device)"
  mkfifo "$d/pipe.obj" || fail "mkfifo"
  scene_refused "$d/pipe.obj" "not a regular file (a FIFO)"
  mkdir "$d/dir.obj"; scene_refused "$d/dir.obj" "not a regular file (a directory)"
  obj "$d/zero_mtl.obj" "$upright" "f 5 6 7 8" "mtllib /dev/zero"
  scene_refused "$d/zero_mtl.obj" "mtllib '/dev/zero' (line 1): /dev/zero: not a regular file (a character device)"
  mkfifo "$d/pipe.mtl" || fail "mkfifo"
  obj "$d/fifo_mtl.obj" "$upright" "f 5 6 7 8" "mtllib pipe.mtl"
  scene_refused "$d/fifo_mtl.obj" "mtllib 'pipe.mtl' (line 1): $d/pipe.mtl: not a regular file (a FIFO)" ;;
too_big)
  # A sparse file one byte over the 256 MiB limit: refused from its size, not read.
  : >"$d/big.obj"; truncate -s 268435457 "$d/big.obj" || fail "truncate"
  scene_refused "$d/big.obj" "268435457 bytes, larger than the limit of 268435456" ;;
bad_numbers)
  obj "$d/nan.obj" "v 1 0 2
v -1 nan 2
v -1 2 2
v 1 2 2
" "f 5 6 7 8"
  scene_refused "$d/nan.obj" "line 9: 'nan' is not a finite number (in 'v')"
  obj "$d/inf.obj" "$upright" "f 5 6 7 8
vn 0 inf 0"
  scene_refused "$d/inf.obj" "line 13: 'inf' is not a finite number (in 'vn')"
  obj "$d/index.obj" "$upright" "f 5 6 7 4294967301"
  scene_refused "$d/index.obj" "line 12: face vertex index 4294967301 is out of range (8 in the file)" ;;
big_face)
  # 1000 vertices on a circle: tinyobjloader's 8-bit count made it a 232-vertex arc.
  awk 'BEGIN { for (i = 0; i < 1000; ++i) { a = -6.283185307 * i / 1000; printf "v %.6f %.6f 2\n", cos(a), 1 + sin(a) } }' >"$d/circle.v"
  face=$(awk 'BEGIN { s = "f"; for (i = 5; i < 1005; ++i) s = s " " i; print s }')
  obj "$d/circle.obj" "$(cat "$d/circle.v")
" "$face"
  scene_refused "$d/circle.obj" "line 1008: a face with 1000 vertices (at most 255" ;;
concave_mirror)
  # An L-shaped mirror: the fan of both methods filled its notch (--compare MAE 0).
  obj "$d/l.obj" "v 1 0 2
v -1 0 2
v -1 2 2
v 0 2 2
v 0 1 2
v 1 1 2
" "f 5 6 7 8 9 10"
  scene_refused "$d/l.obj" "line 14: the 'mirror' polygon is not convex" ;;
tiny_mirror)
  # Its default camera coincided with its centre ("--eye and --at are the same point", exit 2).
  obj "$d/tiny.obj" "v 1e-20 0 2
v -1e-20 0 2
v -1e-20 2e-20 2
v 1e-20 2e-20 2
" "f 5 6 7 8"
  scene_refused "$d/tiny.obj" "line 12: mirror too small" ;;
horizontal_mirror)
  # A floor mirror facing up, no camera options: the default camera used to look
  # straight down it ("--up is parallel to the view direction", exit 2).
  obj "$d/flat.obj" "v -1 0.01 -1
v 1 0.01 -1
v 1 0.01 1
v -1 0.01 1
" "f 5 6 7 8
o post
v 0.2 0 0.2
v 0.4 0 0.2
v 0.3 0.8 0.2
f 9 10 11"
  run --scene "$d/flat.obj" --out "$d/f.png"
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "exit $rc (want 0)"
  [ -s "$d/f.png" ] || fail "no PNG"; grep -q ", ok$" "$d/out" || fail "reflection drawn (status ok)" ;;
unknown_builtin)
  run --scene :bogus --out "$d/x.png"
  [ $rc -eq 2 ] || fail "exit $rc (want 2)"; grep -q "^usage: vcp_mirror" "$d/err" || fail "no usage"
  grep -q -F "unknown built-in scene ':bogus' (the built-ins: :room, :floor-mirror, :tilted-mirror" "$d/err" ||
    fail "message names the built-ins"
  ! grep -q "cannot open" "$d/err" || fail "says 'cannot open'"
  [ ! -e "$d/x.png" ] || fail "wrote a file" ;;
bad_vectors)
  # Numbers are plain decimals, nothing around them (strtod took " 1", "inf", "0x1p3").
  for a in "--eye  1,2,3" "--eye 1, 2,3" "--eye 1,2,3 " "--eye 1,2,\t3" "--at inf,0,0" "--at 0x1p3,0,0" \
           "--up 0,nan,0" "--up 0,0,0" "--fov  60" "--fov 6e1x"; do
    opt=${a%% *}; val=${a#* }
    run "$opt" "$(printf '%b' "$val")" --out "$d/x.png"
    [ $rc -eq 2 ] || fail "'$a' exit $rc (want 2)"
    grep -q "^usage: vcp_mirror" "$d/err" || fail "'$a': no usage on stderr"
    [ ! -e "$d/x.png" ] || fail "'$a' wrote a file"
  done
  run --up 0,0,0 --out "$d/x.png"; grep -q -F -- "--up wants a non-zero x,y,z, got '0,0,0'" "$d/err" || fail "--up 0,0,0 message" ;;
tiny_up)
  # 1e-30,1e-30,0 is a direction (its float length underflows; it is normalised in
  # double): accepted, the picture is the one of --up 1,1,0.
  run --up 1,1,0 --out "$d/a.png"
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "--up 1,1,0 exit $rc"
  run --up 1e-30,1e-30,0 --out "$d/b.png"
  [ $rc -eq 0 ] || fail "--up 1e-30,1e-30,0 exit $rc (want 0)"
  cmp -s "$d/a.png" "$d/b.png" || fail "--up 1e-30,1e-30,0 and --up 1,1,0 differ" ;;
x_scene)
  # The room as .x and as OBJ (sample/vcp_mirror/data): the same picture, byte for byte.
  room=$(dirname "$0")/../../sample/vcp_mirror/data
  run --scene "$room/room.x" --out "$d/x.png"
  skip_if_no_drawing; [ $rc -eq 0 ] || fail "--scene room.x: exit $rc (want 0)"
  run --scene "$room/room.obj" --out "$d/o.png"
  [ $rc -eq 0 ] || fail "--scene room.obj: exit $rc (want 0)"
  cmp -s "$d/x.png" "$d/o.png" || fail "room.x and room.obj draw different pictures" ;;
x_refused)
  # .x scene problems: exit 1, the file and the problem named, no picture.
  x_floor='xof 0302txt 0032
Frame floor { Mesh { 4; -2;0;-2;, 2;0;-2;, 2;0;2;, -2;0;2;; 1; 4;0,3,2,1;; } }'
  printf '%s\n' "$x_floor" >"$d/none.x"
  scene_refused "$d/none.x" "load_x_scene(): $d/none.x: no Frame or Mesh named 'mirror'"
  printf '%s\nFrame mirror { Mesh { 4; 1;0;2;, -1;0;2;, -1;2;2;\n' "$x_floor" >"$d/cut.x"
  scene_refused "$d/cut.x" "load_x_scene(): $d/cut.x: malformed .x file: $d/cut.x: line 4"
  printf 'xof 0302txt 0032\nFrame mirror { Mesh { 4; 1;0;2;, -1;0;2;, -1;2;2;, 1;2;2;; 1; 4;0,1,2,3;; } }\nMesh { 1; nan;0;0;; 0;; }\n' >"$d/nan.x"
  scene_refused "$d/nan.x" "$d/nan.x: line 3"
  printf '%s\nMesh mirror { 4; 1;0;2;, -1;0;2;, -1;2;2;, 1;2;3;; 1; 4;0,1,2,3;; }\n' "$x_floor" >"$d/bent.x"
  scene_refused "$d/bent.x" "line 3: Mesh 'mirror' face 0: the 'mirror' polygon is not planar"
  scene_refused "$d/missing.x" "$d/missing.x: cannot open the file"
  : >"$d/empty.x"; scene_refused "$d/empty.x" "malformed .x file"
  mkfifo "$d/pipe.x" || fail "mkfifo"; scene_refused "$d/pipe.x" "not a regular file (a FIFO)" ;;
*) echo "unknown case $case"; exit 1 ;;
esac
echo "ok: $case"

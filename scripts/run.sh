#!/usr/bin/env bash
# The main job: installs missing packages, builds, and renders the VCP mirror
# sample's pictures into out/: the article's room (default view), a floor
# mirror, a --compare picture (vcp | reference | amplified difference) and
# the two-mirror corridor.
# Extra arguments go to the default-view run (e.g. --eye 1,1.7,-2 --size 1024x768).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release -DD3DX_COMPAT_BUILD_TESTS=OFF \
      -DD3DX_COMPAT_BUILD_BENCH=OFF >/dev/null
cmake --build build/release -j "$(nproc)"
mkdir -p out
exe=build/release/sample/vcp_mirror/vcp_mirror
if [[ ! -x $exe ]]; then
  exec build/release/sample/math_demo/math_demo "$@"
fi
"$exe" --out out/vcp_mirror.png "$@"
"$exe" --scene :floor-mirror --out out/vcp_mirror_floor.png
"$exe" --compare out/vcp_mirror_compare.png
"$exe" --scene :two-mirrors --mirror-depth 4 --out out/vcp_mirror_corridor.png
echo
echo "Pictures in $(pwd)/out/:"
echo "  out/vcp_mirror.png          the article's room, VCP mirror (default view)"
echo "  out/vcp_mirror_floor.png    a floor mirror (horizontal: the world-up fallback)"
echo "  out/vcp_mirror_compare.png  vcp | reference (reflected world + stencil) | |difference| x 8"
echo "  out/vcp_mirror_corridor.png two facing mirrors, reflections of reflections to 4 levels"
echo "More: $exe --help"

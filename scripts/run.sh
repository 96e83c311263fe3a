#!/usr/bin/env bash
# The main job: installs missing packages, builds, and runs the demo, writing
# its pictures under out/. Extra arguments go to the program.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release -DD3DX_COMPAT_BUILD_TESTS=OFF \
      -DD3DX_COMPAT_BUILD_BENCH=OFF >/dev/null
cmake --build build/release -j "$(nproc)"
mkdir -p out
if [[ -x build/release/sample/vcp_mirror/vcp_mirror ]]; then
  exec build/release/sample/vcp_mirror/vcp_mirror --out out/vcp_mirror.png "$@"
else
  exec build/release/sample/math_demo/math_demo "$@"
fi

#!/usr/bin/env bash
# Installs the Debian 12 packages d3dx_compat needs, only those missing.
set -euo pipefail
pkgs=(cmake ninja-build pkg-config g++ clang libclang-rt-14-dev clang-format-14
      libosmesa6-dev libegl-dev libgles-dev libglm-dev
      libgtest-dev libgmock-dev libbenchmark-dev libpng-dev libstb-dev zlib1g-dev libassimp-dev
      libtinyobjloader-dev libcli11-dev gnuplot-nox valgrind
      libfreetype-dev fonts-dejavu-core)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "deps.sh: installing ${missing[*]}" >&2
  if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; else SUDO=; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

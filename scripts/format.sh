#!/usr/bin/env bash
# Formats the library's C/C++ sources (d3dx_compat/ and framework/) with the
# root .clang-format, in place. ctest source.formatted checks the result.
# Usage: scripts/format.sh [--check]
set -euo pipefail
cd "$(dirname "$0")/.."
cf=$(command -v clang-format-14 || command -v clang-format || true)
[[ -n $cf ]] || { echo "format.sh: clang-format not found (apt-get install clang-format-14)" >&2; exit 2; }
mapfile -t files < <(git ls-files 'd3dx_compat/*.cpp' 'd3dx_compat/*.h' 'd3dx_compat/*.c' 'framework/*.cpp' 'framework/*.h')
case "${1:-}" in
  --check) exec "$cf" --style=file --dry-run -Werror "${files[@]}" ;;
  "") exec "$cf" --style=file -i "${files[@]}" ;;
  *) echo "format.sh: unknown argument '$1' (usage: scripts/format.sh [--check])" >&2; exit 2 ;;
esac

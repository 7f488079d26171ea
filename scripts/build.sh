#!/bin/sh
# Configures and builds one build tree: scripts/build.sh DIR [extra cmake options...]
# Uses ccache when it is installed (rebuilds of a fresh clone then take seconds, not
# minutes, on a machine that built the project before); nothing requires it.
set -eu
dir="$1"; shift
launcher=""
if command -v ccache >/dev/null 2>&1; then launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"; fi
# shellcheck disable=SC2086
cmake -S "$(dirname "$0")/.." -B "$dir" -DCMAKE_BUILD_TYPE=Release $launcher "$@" >/dev/null
cmake --build "$dir" -j"$(nproc)"

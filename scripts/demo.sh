#!/bin/sh
# Installs what is missing, builds, and runs the main job on the bundled default: the
# restaurant comparison (serial SHOP2 plan, post-passed SHOP2 plan, CHIMP plan).
set -eu
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" "$root/build" -DSHOPCHIMP_BUILD_TESTS=OFF -DSHOPCHIMP_BUILD_BENCH=OFF
cd "$root"
exec build/cli/shopchimp compare --gantt restaurant-comparison.svg

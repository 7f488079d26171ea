#!/bin/sh
# Installs what is missing, builds, and runs the main job on the bundled default: the
# restaurant comparison (serial SHOP2 plan, post-passed SHOP2 plan, CHIMP plan).
set -eu
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" "$root/build" -DSHOPCHIMP_BUILD_TESTS=OFF -DSHOPCHIMP_BUILD_BENCH=OFF
cd "$root"
shop=domains/shop2/restaurant
chimp=domains/chimp/restaurant
# Serve hot coffee with milk and sugar: SHOP2 serial plan, its post-pass, and CHIMP.
build/cli/shopchimp compare \
  --shop-domain "$shop/restaurant.lisp" "$shop/world.lisp" \
  --shop-problem "$shop/serve-coffee-milk-sugar.lisp" \
  --resources "$shop/resources.tsv" --shop-ms-per-unit 1000 \
  --chimp-domain "$chimp/restaurant.ddl" --chimp-problem "$chimp/serve_coffee.pdl" \
  --gantt restaurant-comparison.svg
echo "Gantt chart: $root/restaurant-comparison.svg"

#!/bin/sh
# Installs what is missing, builds, and runs the main job on the bundled default: every
# problem of the restaurant domain planned by every pipeline (SHOP2 serial, SHOP2 + post-pass,
# CHIMP on the translated domain, ...) under one model, written as a campaign report.
set -eu
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" "$root/build" -DSHOPCHIMP_BUILD_TESTS=OFF -DSHOPCHIMP_BUILD_BENCH=OFF
cd "$root"
shop=domains/shop2/restaurant
out=restaurant-comparison
# A fresh report each time (a kept folder would be resumed, not replanned).
rm -rf "$out"
build/cli/shopchimp compare "$shop/restaurant.lisp" "$shop/world.lisp" \
  "$shop/serve-coffee-1.lisp" "$shop/serve-coffee-unknown.lisp" "$shop/serve-coffee-held-blocked.lisp" \
  "$shop/move-object-1.lisp" "$shop/clear-table-1.lisp" "$shop/serve-lifted-coffee.lisp" \
  "$shop/move-object-on-tray.lisp" "$shop/serve-coffee-milk-sugar.lisp" \
  --all-problems --model "$shop/restaurant.model" --time-limit 10 --out "$out"
echo
echo "Table: $root/$out/results.csv"
echo "Report: $root/$out/report.html (also $out/report.md; plans as JSON in $out/problems/)"

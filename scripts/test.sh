#!/bin/sh
# Installs what is missing, builds, and runs the whole test suite twice: optimised, and
# under AddressSanitizer + UndefinedBehaviorSanitizer.
set -eu
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" "$root/build" -DSHOPCHIMP_BUILD_BENCH=OFF
(cd "$root/build" && ctest --output-on-failure -j"$(nproc)")
"$root/scripts/build.sh" "$root/build-asan" -DSHOPCHIMP_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHOPCHIMP_BUILD_BENCH=OFF
(cd "$root/build-asan" && ctest --output-on-failure -j"$(nproc)")

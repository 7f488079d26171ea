#!/bin/sh
# Installs what is missing, builds, and runs the whole test suite twice: optimised, and
# under AddressSanitizer + UndefinedBehaviorSanitizer. The build options are set explicitly
# because build/ may come from ./scripts/demo.sh, whose cache has the tests switched off;
# ctest fails when it finds no test, so a misconfigured tree cannot pass silently.
set -eu
root="$(cd "$(dirname "$0")/.." && pwd)"
# The IPC verifier's tests (tests/hddl/ipc_benchmark_test.cpp) run when PANDAPIPARSER names a
# pandaPIparser and skip otherwise; a build beside the checkout (docs/hddl.md) is used when
# the variable is unset.
if [ -z "${PANDAPIPARSER:-}" ] && [ -x "$root/../ext/pandaPIparser/pandaPIparser" ]; then
  PANDAPIPARSER="$(cd "$root/../ext/pandaPIparser" && pwd)/pandaPIparser"
  export PANDAPIPARSER
fi
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" "$root/build" -DSHOPCHIMP_BUILD_TESTS=ON -DSHOPCHIMP_BUILD_BENCH=OFF -DSHOPCHIMP_SANITIZE=OFF
(cd "$root/build" && ctest --output-on-failure --no-tests=error -j"$(nproc)")
"$root/scripts/build.sh" "$root/build-asan" -DSHOPCHIMP_BUILD_TESTS=ON -DSHOPCHIMP_SANITIZE=ON \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHOPCHIMP_BUILD_BENCH=OFF
(cd "$root/build-asan" && ctest --output-on-failure --no-tests=error -j"$(nproc)")

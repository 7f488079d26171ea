#!/bin/sh
# Installs the Debian packages shopchimp needs, if any is missing.
set -eu
# chromium: tests/evaluation renders the campaign report headless and checks what it shows.
# python3-pybind11, python3-dev: the Python module over the library API (python/);
# python3-pytest: its tests, which ctest runs.
packages="g++ cmake make libboost-dev libfmt-dev libcli11-dev libgtest-dev libbenchmark-dev chromium python3-dev python3-pybind11 python3-pytest"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
echo "installing:$missing"
if [ "$(id -u)" -eq 0 ]; then SUDO=""; else SUDO="sudo"; fi
$SUDO apt-get update -qq
# shellcheck disable=SC2086
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq $missing

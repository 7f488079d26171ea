#!/bin/sh
# Builds the libFuzzer targets (clang, ASan+UBSan) in build-fuzz/ and runs each for
# SECONDS (default 60) on seeds from the bundled domains and the error corpus (plus
# ../shared when present). Findings are written to build-fuzz/findings/<target>/.
# A longer run: ./scripts/fuzz.sh 3600
set -eu
seconds=${1:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
out=$root/build-fuzz
cmake -S "$root" -B "$out" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DCMAKE_CXX_COMPILER=clang++ \
  -DSHOPCHIMP_FUZZ=ON -DSHOPCHIMP_BUILD_TESTS=OFF -DSHOPCHIMP_BUILD_BENCH=OFF >/dev/null
cmake --build "$out" -j2 --target fuzz_shop_loader fuzz_chimp_reader

seeds=$out/seeds
rm -rf "$seeds"
mkdir -p "$seeds/shop" "$seeds/chimp"
cp "$root"/domains/shop2/restaurant/*.lisp "$root"/tests/shop_cli/cases/*.lisp "$root"/fuzz/regression/shop_loader/* "$seeds/shop/"
cp "$root"/fuzz/regression/chimp_reader/* "$seeds/chimp/"
shared=$root/../shared/oracle/shop3
if [ -d "$shared" ]; then
  find "$shared" -name '*.lisp' -size -20k | head -200 | while read -r f; do
    cp "$f" "$seeds/shop/$(echo "$f" | tr / _)"
  done
fi
# A CHIMP seed is a domain, a line "%%", then one of its problems.
for pdl in "$root"/domains/chimp/restaurant/*.pdl; do
  { cat "$root/domains/chimp/restaurant/restaurant.ddl"; printf '\n%%%%\n'; cat "$pdl"; } > "$seeds/chimp/$(basename "$pdl")"
done

for target in shop_loader chimp_reader; do
  corpus=$out/corpus/$target
  findings=$out/findings/$target
  mkdir -p "$corpus" "$findings"
  dir=$seeds/shop
  [ "$target" = chimp_reader ] && dir=$seeds/chimp
  "$out/fuzz/fuzz_$target" "$corpus" "$dir" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
    -max_len=65536 -close_fd_mask=3 -artifact_prefix="$findings/" -print_final_stats=1 2>&1 |
    grep -E '^(stat::|#[0-9]+ +DONE|==[0-9]+==ERROR|SUMMARY)' || true
done

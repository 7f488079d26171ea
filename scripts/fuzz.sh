#!/bin/sh
# Builds the libFuzzer targets (clang, ASan+UBSan) in build-fuzz/ and runs each for
# SECONDS (default 60) on seeds from the bundled files, fuzz/seeds/ and fuzz/regression/
# (plus ../shared when present). Findings are written to build-fuzz/findings/<target>/.
# Everything runs at the lowest CPU priority (nice 19), one process per target in turn.
# A longer run: ./scripts/fuzz.sh 3600; some targets only: ./scripts/fuzz.sh 600 plan_reader lisp_eval
set -eu
seconds=${1:-60}
[ $# -gt 0 ] && shift
targets=${*:-shop_loader chimp_reader plan_reader execution_model lisp_eval}
root=$(cd "$(dirname "$0")/.." && pwd)
out=$root/build-fuzz
shared=$root/../shared/oracle
nice -n 19 cmake -S "$root" -B "$out" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DCMAKE_CXX_COMPILER=clang++ \
  -DSHOPCHIMP_FUZZ=ON -DSHOPCHIMP_BUILD_TESTS=OFF -DSHOPCHIMP_BUILD_BENCH=OFF >/dev/null
for target in $targets; do
  nice -n 19 cmake --build "$out" -j2 --target "fuzz_$target"
done

# copy_seeds DIR FILE...: each file into DIR under a name made of its path.
copy_seeds() {
  dir=$1
  shift
  for f in "$@"; do
    [ -f "$f" ] && cp "$f" "$dir/$(echo "$f" | sed "s|^$shared/||; s|^$root/||" | tr / _)"
  done
  return 0
}
# shared_seeds DIR COUNT FIND-ARGS...: up to COUNT files of ../shared/oracle under 20 KB.
shared_seeds() {
  dir=$1
  count=$2
  shift 2
  [ -d "$shared" ] || return 0
  find "$shared" "$@" -size -20k | sort | head -"$count" | while read -r f; do copy_seeds "$dir" "$f"; done
}
# joined_seed DIR NAME FIRST SECOND: FIRST, a line "%%", then SECOND (a domain and its
# problem, a model and a plan).
joined_seed() {
  { cat "$3"; printf '\n%%%%\n'; cat "$4"; } > "$1/$2"
}

seeds=$out/seeds
rm -rf "$seeds"
for target in $targets; do
  dir=$seeds/$target
  mkdir -p "$dir"
  copy_seeds "$dir" "$root"/fuzz/regression/"$target"/* "$root"/fuzz/seeds/"$target"/*
  case $target in
    shop_loader)
      copy_seeds "$dir" "$root"/domains/shop2/*/*.lisp "$root"/tests/shop_cli/cases/*.lisp
      # One input is one text: a domain, its world and a problem together, so that the search runs.
      r=$root/domains/shop2/restaurant
      for problem in "$r"/*-*.lisp; do
        cat "$r/restaurant.lisp" "$r/world.lisp" "$problem" > "$dir/restaurant+$(basename "$problem")"
      done
      cat "$root/domains/shop2/dwr/dwr.lisp" "$root/domains/shop2/dwr/dwr-g4-s1.lisp" > "$dir/dwr+dwr-g4-s1.lisp"
      shared_seeds "$dir" 200 -path '*/shop3/*' -name '*.lisp' ;;
    chimp_reader)
      for pdl in "$root"/domains/chimp/restaurant/*.pdl; do
        joined_seed "$dir" "$(basename "$pdl")" "$root/domains/chimp/restaurant/restaurant.ddl" "$pdl"
      done
      # The oracle's domains alone, and its RACE domain with its problems.
      shared_seeds "$dir" 20 -path '*/chimp/inputs/*' -name '*.ddl'
      race=$shared/chimp/inputs/domains/race_domain.ddl
      [ -f "$race" ] && find "$shared/chimp/inputs/problems" -name '*.pdl' -size -20k | sort | head -60 | while read -r pdl; do
        joined_seed "$dir" "race-$(basename "$pdl")" "$race" "$pdl"
      done ;;
    plan_reader)
      copy_seeds "$dir" "$root"/domains/shop2/*/expected/*.plan
      shared_seeds "$dir" 100 -path '*/shop3/*' -name '*.plan'
      shared_seeds "$dir" 100 -path '*/ipc/*/plans/*' -name '*.plan' ;;
    execution_model)
      copy_seeds "$dir" "$root"/domains/shop2/*/*.model "$root"/examples/race/pr2.model
      for plan in "$root"/domains/shop2/restaurant/expected/*.plan; do
        joined_seed "$dir" "restaurant-$(basename "$plan")" "$root/domains/shop2/restaurant/restaurant.model" "$plan"
      done
      [ -d "$shared/shop3/race/plans" ] && for plan in "$shared"/shop3/race/plans/*.plan; do
        joined_seed "$dir" "race-$(basename "$plan")" "$root/examples/race/pr2.model" "$plan"
      done ;;
    lisp_eval)
      copy_seeds "$dir" "$root"/domains/shop2/*/*.lisp
      shared_seeds "$dir" 50 -path '*/shop3/*' -name '*.lisp' ;;
  esac
done

# The longest input each target makes (docs/fuzzing.md, "Throughput"): an input costs about
# its length, and longer seeds are cut to it. The CHIMP seeds, a domain and a problem, are
# 24-28 KB; the SHOP seeds that reach the search are up to 40 KB, the oracle files up to 20.
max_len() {
  case $1 in
    shop_loader) echo 16384 ;;
    chimp_reader) echo 32768 ;;
    plan_reader) echo 8192 ;;
    *) echo 4096 ;;
  esac
}
# A quarantine of 32 MB instead of 256: freed memory is reused sooner (a use after free is
# still found while less than 32 MB was freed since), which halves the page faults and the
# resident set of the plan reader target.
export ASAN_OPTIONS=${ASAN_OPTIONS:-quarantine_size_mb=32}
for target in $targets; do
  corpus=$out/corpus/$target
  findings=$out/findings/$target
  mkdir -p "$corpus" "$findings"
  nice -n 19 "$out/fuzz/fuzz_$target" "$corpus" "$seeds/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -detect_leaks=0 \
    -max_len="$(max_len "$target")" -close_fd_mask=3 -artifact_prefix="$findings/" -print_final_stats=1 2>&1 |
    grep -E '^(stat::|#[0-9]+[[:space:]]+(INITED|DONE)|==[0-9]+==ERROR|SUMMARY)' || true
done

#!/usr/bin/env bash
# The IPC 2020 total-order benchmark of ../shared/oracle/ipc (98 problems, 18 domains):
# plans every problem with `shopchimp shop DOMAIN PROBLEM --format ipc` under a time and
# memory limit, checks every plan with `shopchimp validate` (decomposition check), and prints
# per domain the solved and verified counts beside HyperTensioN's and SHOP3's recorded ones,
# then the time ratios against hyper-cpp's recorded times on the problems both solve: our
# whole-process wall time, our in-process time (read + compile + search, from --stats), the
# CPU time of the same in-process part (--stats), and the whole process's CPU time (user +
# system, /usr/bin/time); the CPU times are what a shared, loaded machine does not inflate.
# Each problem's peak resident memory (/usr/bin/time %M) goes into the results too.
#   bench/ipc/ipc_bench.sh [SHOPCHIMP] [ORACLE_DIR] [OUT_DIR]
# Environment: TIME_LIMIT (s, default 10), MEMORY_LIMIT (MB, default 1024),
# VERIFY_LIMIT (s, default 60).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${1:-$here/../../build/cli/shopchimp}
oracle=${2:-$here/../../../shared/oracle/ipc}
out=${3:-ipc-bench}
time_limit=${TIME_LIMIT:-10}
memory_limit=${MEMORY_LIMIT:-1024}
verify_limit=${VERIFY_LIMIT:-60}
mkdir -p "$out/plans"
results="$out/results.tsv"
printf 'domain\tproblem\tstatus\tplan_length\tms\tverified\tinprocess_ms\tinprocess_cpu_ms\tprocess_cpu_ms\tpeak_kb\n' >"$results"
timer=()
[ -x /usr/bin/time ] && timer=(/usr/bin/time -f '%U %S %M')
for dir in "$oracle"/*/hddl; do
  domain=$(basename "$(dirname "$dir")")
  for problem_file in "$dir"/*.hddl; do
    [ "$(basename "$problem_file")" = domain.hddl ] && continue
    problem=$(basename "$problem_file" .hddl)
    plan="$out/plans/$domain.$problem.plan"
    start=$(date +%s%N)
    set +e
    # The outer timeout only guards against a search that stops answering its own limit.
    timeout $((time_limit + 20)) ${timer[@]+"${timer[@]}" -o "$plan.time"} "$bin" shop "$dir/domain.hddl" "$problem_file" \
      --format ipc --stats --time-limit "$time_limit" --memory-limit "$memory_limit" >"$plan" 2>"$plan.err"
    code=$?
    set -e
    ms=$(( ($(date +%s%N) - start) / 1000000 ))
    case $code in
      0) status=ok ;; 1) status=noplan ;; 3) status=limit ;; 124) status=hung ;; *) status=error ;;
    esac
    length=-; verified=na
    # In-process time (read, compile, search; no process start) from the --stats line.
    inproc=$(sed -n 's/.*, \([0-9.]*\) s read+compile+search$/\1/p' "$plan.err" | awk '{printf "%.1f", $1 * 1000}')
    [ -n "$inproc" ] || inproc=-
    inproc_cpu=$(sed -n 's/.*, \([0-9.]*\) s cpu, [0-9.]* s read+compile+search$/\1/p' "$plan.err" | awk '{printf "%.1f", $1 * 1000}')
    [ -n "$inproc_cpu" ] || inproc_cpu=-
    proc_cpu=-; peak=-
    if [ -s "$plan.time" ]; then
      read -r user sys peak < <(tail -1 "$plan.time") || true
      proc_cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN{printf "%.1f", (u + s) * 1000}')
      [ -n "$peak" ] || peak=-
    fi
    if [ $status = ok ]; then
      length=$(awk '/^==>/{on=1;next} /^root/{on=0} on&&NF{n++} END{print n+0}' "$plan")
      if "$bin" validate "$dir/domain.hddl" "$problem_file" "$plan" --time-limit "$verify_limit" \
           --memory-limit "$memory_limit" >"$plan.verdict" 2>&1; then verified=yes; else verified=no; fi
    else
      rm -f "$plan"
    fi
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$domain" "$problem" "$status" "$length" "$ms" "$verified" "$inproc" \
      "$inproc_cpu" "$proc_cpu" "$peak" | tee -a "$results"
  done
done
"$here/ipc_table.sh" "$results" "$oracle/results.tsv" | tee "$out/table.md"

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
# VERIFY_LIMIT (s, default 60), VERIFY_MEMORY_LIMIT (MB, default 4096: checking a plan holds
# the plan beside the search, Towers pfile_18's 262 143 steps need 1.7 GB).
# HyperTensioN in the same run: HYPERTENSION names a HyperTensioN checkout (the directory of
# its Hype.rb); when it is set and `ruby` is on the PATH, every problem is also planned by
# hyper-rb (`ruby -s Hype.rb -IPC DOMAIN PROBLEM typredicate pullup dejavu run`, the IPC 2020
# configuration) and, unless HYPERTENSION_CPP=0 or no C++ compiler ($CXX, else g++) is found,
# by hyper-cpp (Hype's `cpp` output compiled with -D IPC -O3; its translation and compilation
# are timed apart, as prep). Both run under the same time limit, with a 1 GiB Ruby VM stack and
# an unlimited native stack as in the oracle's runs, address space limited to
# HYPERTENSION_MEMORY_LIMIT (MB, default 4096; HyperTensioN has no limit of its own), on copies of the two files (Hype writes
# its output beside the domain). Their results go to OUT_DIR/hyper.tsv and the table adds
# their same-run solved counts and CPU-time ratios. Without HYPERTENSION nothing of this runs.
# Whole-process CPU times come from `perf stat -e task-clock` where perf works (0.01 ms),
# else from /usr/bin/time (10 ms steps).
# The IPC's verifier in the same run: PANDAPIPARSER names a pandaPIparser executable (built
# outside the repository, docs/hddl.md); every plan is then also checked by
# `pandaPIparser -C -v DOMAIN PROBLEM PLAN` (strict mode) under PANDA_LIMIT (s, default 120;
# the oracle's verification limit) with an unlimited native stack (its plan execution recurses
# once per plan step) and PANDA_MEMORY_LIMIT (MB of address space, default 4096). Its verdict goes into column `panda` (yes / no / limit: no verdict in
# time / error: no verdict, e.g. a crash; na without a plan or without PANDAPIPARSER).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${1:-$here/../../build/cli/shopchimp}
oracle=${2:-$here/../../../shared/oracle/ipc}
out=${3:-ipc-bench}
time_limit=${TIME_LIMIT:-10}
memory_limit=${MEMORY_LIMIT:-1024}
verify_limit=${VERIFY_LIMIT:-60}
verify_memory_limit=${VERIFY_MEMORY_LIMIT:-4096}
hyper=${HYPERTENSION:-}
hyper_memory_limit=${HYPERTENSION_MEMORY_LIMIT:-4096}
panda=${PANDAPIPARSER:-}
panda_limit=${PANDA_LIMIT:-120}
panda_memory_limit=${PANDA_MEMORY_LIMIT:-4096}
if [ -n "$panda" ] && [ ! -x "$panda" ]; then
  echo "PANDAPIPARSER=$panda is not an executable; the pandaPIparser check is skipped" >&2
  panda=
fi
if [ -n "$hyper" ]; then
  if ! command -v ruby >/dev/null || [ ! -f "$hyper/Hype.rb" ]; then
    echo "HYPERTENSION=$hyper: no ruby on the PATH or no Hype.rb there; HyperTensioN is skipped" >&2
    hyper=
  else
    hyper=$(cd "$hyper" && pwd)
  fi
fi
cxx=
if [ -n "$hyper" ] && [ "${HYPERTENSION_CPP:-1}" != 0 ]; then
  cxx=${CXX:-g++}
  command -v "$cxx" >/dev/null || { echo "no C++ compiler ($cxx): hyper-cpp is skipped" >&2; cxx=; }
fi
mkdir -p "$out/plans"
out=$(cd "$out" && pwd)  # HyperTensioN runs in its own directory
results="$out/results.tsv"
printf 'domain\tproblem\tstatus\tplan_length\tms\tverified\tinprocess_ms\tinprocess_cpu_ms\tprocess_cpu_ms\tpeak_kb\tpanda\n' >"$results"
timer=()
[ -x /usr/bin/time ] && timer=(/usr/bin/time -f '%U %S %M')
use_perf=
perf stat -x, -e task-clock -o /dev/null true >/dev/null 2>&1 && use_perf=1
# measured PREFIX LIMIT CMD...: runs CMD under `timeout LIMIT`, stdout/stderr to PREFIX.out /
# PREFIX.err; leaves the exit code in $code and "cpu_ms peak_kb" in $cpu_ms / $peak_kb.
measured() {
  local prefix=$1 limit=$2; shift 2
  local clock=()
  [ -n "$use_perf" ] && clock=(perf stat -x, -e task-clock -o "$prefix.clock")
  rm -f "$prefix.time" "$prefix.clock"
  set +e
  timeout "$limit" ${timer[@]+"${timer[@]}" -o "$prefix.time"} ${clock[@]+"${clock[@]}"} "$@" >"$prefix.out" 2>"$prefix.err"
  code=$?
  set -e
  cpu_ms=-; peak_kb=-
  local user sys peak
  if [ -s "$prefix.time" ]; then
    read -r user sys peak < <(tail -1 "$prefix.time") || true
    cpu_ms=$(awk -v u="$user" -v s="$sys" 'BEGIN{printf "%.1f", (u + s) * 1000}')
    [ -n "$peak" ] && peak_kb=$peak
  fi
  if [ -s "$prefix.clock" ]; then
    local c
    c=$(awk -F, '$3 == "task-clock" && $1 + 0 > 0 {printf "%.2f", $1}' "$prefix.clock")
    [ -n "$c" ] && cpu_ms=$c
  fi
  return 0
}
# panda_verdict DOMAIN_FILE PROBLEM_FILE PLAN: pandaPIparser's verdict on the plan (see above),
# its output in PLAN.panda.
panda_verdict() {
  local rc
  set +e
  (ulimit -s unlimited 2>/dev/null; ulimit -v $((panda_memory_limit * 1024)); timeout "$panda_limit" "$panda" -C -v "$1" "$2" "$3") >"$3.panda" 2>&1
  rc=$?
  set -e
  if [ $rc = 124 ]; then echo limit
  elif [ $rc = 0 ] && grep -q '^Plan verification result: true' "$3.panda"; then echo yes
  elif [ $rc = 1 ] && grep -q '^Plan verification result: false' "$3.panda"; then echo no
  else echo error; fi
}
# IPC plan length: the lines between ==> and root.
plan_length() { awk '/^==>/{on=1;next} /^root/{on=0} on&&NF{n++} END{print n+0}' "$1"; }
hyper_results="$out/hyper.tsv"
if [ -n "$hyper" ]; then
  mkdir -p "$out/hyper"
  printf 'domain\tproblem\tplanner\tstatus\tplan_length\tprocess_cpu_ms\tpeak_kb\tinprocess_ms\tprep_ms\n' >"$hyper_results"
fi
# run_hyper DOMAIN PROBLEM DOMAIN_FILE PROBLEM_FILE: hyper-rb, then hyper-cpp, on copies.
run_hyper() {
  local domain=$1 problem=$2 work="$out/hyper/$1.$2" status length inproc prep start
  rm -rf "$work"; mkdir -p "$work"
  cp "$3" "$work/domain.hddl"; cp "$4" "$work/problem.hddl"
  (ulimit -s unlimited 2>/dev/null; ulimit -v $((hyper_memory_limit * 1024)); export RUBY_THREAD_VM_STACK_SIZE=1073741824; cd "$hyper"
   measured "$work/rb" "$time_limit" ruby -s Hype.rb -IPC "$work/domain.hddl" "$work/problem.hddl" typredicate pullup dejavu run
   hyper_row "$domain" "$problem" hyper-rb "$work/rb" "$(sed -n 's/^Total time: \([0-9.e-]*\)s$/\1/p' "$work/rb.out" | awk '{printf "%.1f", $1 * 1000}')" -)
  [ -n "$cxx" ] || return 0
  start=$(date +%s%N)
  set +e
  (cd "$hyper" && timeout 120 ruby Hype.rb "$work/domain.hddl" "$work/problem.hddl" typredicate pullup dejavu cpp) >"$work/cpp.hype" 2>&1 &&
    timeout 300 "$cxx" -D IPC -O3 "$work/domain.hddl.cpp" -o "$work/cpp.bin" >"$work/cpp.cxx" 2>&1
  local built=$?
  set -e
  prep=$(( ($(date +%s%N) - start) / 1000000 ))
  if [ $built != 0 ]; then
    printf '%s\t%s\thyper-cpp\terror\t-\t-\t-\t-\t%s\n' "$domain" "$problem" "$prep" >>"$hyper_results"
    return 0
  fi
  (ulimit -s unlimited 2>/dev/null; ulimit -v $((hyper_memory_limit * 1024)); measured "$work/cpp" "$time_limit" "$work/cpp.bin"
   hyper_row "$domain" "$problem" hyper-cpp "$work/cpp" - "$prep")
  rm -f "$work/cpp.bin" "$work/domain.hddl.cpp"
}
# hyper_row DOMAIN PROBLEM PLANNER PREFIX INPROC PREP: one line of hyper.tsv from $code etc.
hyper_row() {
  local status length=-
  case $code in
    0) if grep -q '^==>' "$4.out"; then status=ok; length=$(plan_length "$4.out"); else status=noplan; fi ;;
    124) status=limit ;;
    *) if grep -q 'Planning failed' "$4.err"; then status=noplan; else status=error; fi ;;
  esac
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$1" "$2" "$3" "$status" "$length" "$cpu_ms" "$peak_kb" "${5:--}" "$6" \
    | tee -a "$hyper_results"
}
for dir in "$oracle"/*/hddl; do
  domain=$(basename "$(dirname "$dir")")
  for problem_file in "$dir"/*.hddl; do
    [ "$(basename "$problem_file")" = domain.hddl ] && continue
    problem=$(basename "$problem_file" .hddl)
    plan="$out/plans/$domain.$problem.plan"
    start=$(date +%s%N)
    # The outer timeout only guards against a search that stops answering its own limit.
    measured "$plan" $((time_limit + 20)) "$bin" shop "$dir/domain.hddl" "$problem_file" \
      --format ipc --stats --time-limit "$time_limit" --memory-limit "$memory_limit"
    mv "$plan.out" "$plan"
    ms=$(( ($(date +%s%N) - start) / 1000000 ))
    case $code in
      0) status=ok ;; 1) status=noplan ;; 3) status=limit ;; 124) status=hung ;; *) status=error ;;
    esac
    length=-; verified=na; panda_ok=na
    # In-process time (read, compile, search; no process start) from the --stats line.
    inproc=$(sed -n 's/.*, \([0-9.]*\) s read+compile+search$/\1/p' "$plan.err" | awk '{printf "%.1f", $1 * 1000}')
    [ -n "$inproc" ] || inproc=-
    inproc_cpu=$(sed -n 's/.*, \([0-9.]*\) s cpu, [0-9.]* s read+compile+search$/\1/p' "$plan.err" | awk '{printf "%.1f", $1 * 1000}')
    [ -n "$inproc_cpu" ] || inproc_cpu=-
    proc_cpu=$cpu_ms; peak=$peak_kb
    if [ $status = ok ]; then
      length=$(plan_length "$plan")
      if "$bin" validate "$dir/domain.hddl" "$problem_file" "$plan" --time-limit "$verify_limit" \
           --memory-limit "$verify_memory_limit" >"$plan.verdict" 2>&1; then verified=yes; else verified=no; fi
      [ -z "$panda" ] || panda_ok=$(panda_verdict "$dir/domain.hddl" "$problem_file" "$plan")
    else
      rm -f "$plan"
    fi
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$domain" "$problem" "$status" "$length" "$ms" "$verified" "$inproc" \
      "$inproc_cpu" "$proc_cpu" "$peak" "$panda_ok" | tee -a "$results"
    [ -z "$hyper" ] || run_hyper "$domain" "$problem" "$dir/domain.hddl" "$problem_file"
  done
done
if [ -n "$hyper" ]; then
  "$here/ipc_table.sh" "$results" "$oracle/results.tsv" "$hyper_results" | tee "$out/table.md"
else
  "$here/ipc_table.sh" "$results" "$oracle/results.tsv" | tee "$out/table.md"
fi

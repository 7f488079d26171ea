#!/usr/bin/env bash
# The table of ipc_bench.sh: per domain "solved/verified" of shopchimp beside the recorded
# "solved/verified" of hyper-rb, hyper-cpp, shop3 and shop3-hype, the totals, and the time
# ratio shopchimp / hyper-cpp (wall ms of the whole run against hyper-cpp's median_ms, which
# excludes its translation and compilation) on the problems both solve, and the same for our
# in-process time (column 7 of our results, when present), the in-process and whole-process
# CPU times (columns 8, 9) and the largest peak resident memory (column 10). When column 11
# holds pandaPIparser's verdicts (a run with PANDAPIPARSER set), the column "pandaPIparser"
# counts the plans it verified, and the plans without a "yes" are listed with their verdict.
# With a third file (OUT_DIR/hyper.tsv of a run with HYPERTENSION set) the table also has the
# solved counts of hyper-rb and hyper-cpp in the same run (columns "rb run", "cpp run"), and
# the CPU-time ratios against them on the problems both solve in that run: our whole-process
# and in-process CPU time against the whole-process CPU time of `ruby Hype.rb ... run` and of
# the compiled hyper-cpp binary (its translation and compilation excluded).
#   bench/ipc/ipc_table.sh OUR_RESULTS.tsv ORACLE_RESULTS.tsv [HYPER_RESULTS.tsv]
set -euo pipefail
awk -F'\t' '
  FNR == 1 { file++; next }
  file == 1 { key = $1 SUBSEP $2; ours[key] = $3; ourms[key] = $5; ourver[key] = $6; ourin[key] = $7
              ourcpu[key] = $8; ourproc[key] = $9
              if ($3 == "ok" && $11 != "" && $11 != "na") { panda = 1; pandaver[key] = $11 }
              if ($10 != "" && $10 != "-" && $10 + 0 > peak) { peak = $10 + 0; peakat = $1 " " $2 " (" $3 ")" }
              if (!($1 in n)) order[++domains] = $1; n[$1]++; next }
  file == 2 { peer[$3] = 1; if ($4 == "ok") { solved[$1, $3]++; if ($7 == "yes") ver[$1, $3]++ }
              if ($3 == "hyper-cpp" && $4 == "ok") cpp[$1 SUBSEP $2] = $6; next }
  file == 3 { same = 1; key = $1 SUBSEP $2
              if ($4 == "ok") { run[$1, $3]++
                if ($6 != "-" && $6 + 0 > 0) { if ($3 == "hyper-rb") rbcpu[key] = $6; else if ($3 == "hyper-cpp") cppcpu[key] = $6 } }
              if ($7 != "" && $7 != "-" && $7 + 0 > hpeak[$3]) { hpeak[$3] = $7 + 0; hpeakat[$3] = $1 " " $2 " (" $4 ")" }
              next }
  END {
    split("hyper-rb hyper-cpp shop3 shop3-hype", peers, " ")
    head = "| domain | n | shopchimp | hyper-rb | hyper-cpp | shop3 | shop3-hype |"; rule = "|---|---|---|---|---|---|---|"
    if (panda) { head = head " pandaPIparser |"; rule = rule "---|" }
    if (same) { head = head " rb run | cpp run |"; rule = rule "---|---|" }
    print head; print rule
    for (i = 1; i <= domains; i++) {
      d = order[i]; s = 0; v = 0; pv = 0
      for (k in ours) { split(k, kk, SUBSEP); if (kk[1] == d && ours[k] == "ok") { s++; if (ourver[k] == "yes") v++; if ((k in pandaver) && pandaver[k] == "yes") pv++ } }
      tot += s; totv += v; totn += n[d]; totpv += pv
      line = sprintf("| %s | %d | %d/%d", d, n[d], s, v)
      for (p = 1; p <= 4; p++) { line = line sprintf(" | %d/%d", solved[d, peers[p]], ver[d, peers[p]]); ptot[p] += solved[d, peers[p]]; pver[p] += ver[d, peers[p]] }
      if (panda) line = line sprintf(" | %d", pv)
      if (same) { line = line sprintf(" | %d | %d", run[d, "hyper-rb"], run[d, "hyper-cpp"]); rbtot += run[d, "hyper-rb"]; cpptot += run[d, "hyper-cpp"] }
      print line " |"
    }
    line = sprintf("| total | %d | %d/%d", totn, tot, totv)
    for (p = 1; p <= 4; p++) line = line sprintf(" | %d/%d", ptot[p], pver[p])
    if (panda) line = line sprintf(" | %d", totpv)
    if (same) line = line sprintf(" | %d | %d", rbtot, cpptot)
    print line " |"
    # The plans pandaPIparser did not verify, sorted (the order of `for (k in a)` is unspecified).
    m = 0
    for (k in pandaver) if (pandaver[k] != "yes") { split(k, kk, SUBSEP); unverified[++m] = kk[1] " " kk[2] ": " pandaver[k] }
    for (i = 2; i <= m; i++) { x = unverified[i]; j = i - 1; while (j > 0 && unverified[j] > x) { unverified[j + 1] = unverified[j]; j-- } unverified[j + 1] = x }
    if (m > 0) print "\nplans pandaPIparser did not verify (no: rejected, limit: no verdict in time, error: no verdict):"
    for (i = 1; i <= m; i++) print "- " unverified[i]
    ratios("shopchimp/hyper-cpp (recorded)", "wall time", ourms, cpp)
    ratios("shopchimp/hyper-cpp (recorded)", "in-process time (read+compile+search)", ourin, cpp)
    ratios("shopchimp/hyper-cpp (recorded)", "in-process CPU time (read+compile+search)", ourcpu, cpp)
    ratios("shopchimp/hyper-cpp (recorded)", "whole-process CPU time (user+system)", ourproc, cpp)
    if (same) {
      ratios("shopchimp/hyper-rb (same run)", "whole-process CPU time / its whole-process CPU time", ourproc, rbcpu)
      ratios("shopchimp/hyper-rb (same run)", "in-process CPU time / its whole-process CPU time", ourcpu, rbcpu)
      ratios("shopchimp/hyper-cpp (same run)", "whole-process CPU time / its binary'"'"'s CPU time", ourproc, cppcpu)
      ratios("shopchimp/hyper-cpp (same run)", "in-process CPU time / its binary'"'"'s CPU time", ourcpu, cppcpu)
    }
    if (peak > 0) printf "\nlargest peak resident memory: %.0f MB, %s\n", peak / 1024, peakat
    for (p in hpeak) printf "largest peak resident memory of %s (same run): %.0f MB, %s\n", p, hpeak[p] / 1024, hpeakat[p]
  }
  # Ratios t/base over the problems both solve (and that have both times).
  function ratios(who, what, t, base,    k, m, r, at, i, j, x, y, med) {
    m = 0
    for (k in ours) if (ours[k] == "ok" && (k in base) && base[k] > 0 && t[k] != "" && t[k] != "-") { r[++m] = t[k] / base[k]; split(k, kk, SUBSEP); at[m] = kk[1] " " kk[2] }
    if (m == 0) return
    # insertion sort: m is at most 98
    for (i = 2; i <= m; i++) { x = r[i]; y = at[i]; j = i - 1; while (j > 0 && r[j] > x) { r[j + 1] = r[j]; at[j + 1] = at[j]; j-- } r[j + 1] = x; at[j + 1] = y }
    med = (m % 2) ? r[(m + 1) / 2] : (r[m / 2] + r[m / 2 + 1]) / 2
    printf "\n%s %s on the %d problems both solve: median ratio %.2f, best %.2f, worst %.2f (%s)\n", who, what, m, med, r[1], r[m], at[m]
  }' "$@"

#!/usr/bin/env bash
# The table of ipc_bench.sh: per domain "solved/verified" of shopchimp beside the recorded
# "solved/verified" of hyper-rb, hyper-cpp, shop3 and shop3-hype, the totals, and the time
# ratio shopchimp / hyper-cpp (wall ms of the whole run against hyper-cpp's median_ms, which
# excludes its translation and compilation) on the problems both solve, and the same for our
# in-process time (column 7 of our results, when present), the in-process and whole-process
# CPU times (columns 8, 9) and the largest peak resident memory (column 10).
#   bench/ipc/ipc_table.sh OUR_RESULTS.tsv ORACLE_RESULTS.tsv
set -euo pipefail
awk -F'\t' '
  FNR == 1 { next }
  NR == FNR { key = $1 SUBSEP $2; ours[key] = $3; ourms[key] = $5; ourver[key] = $6; ourin[key] = $7
              ourcpu[key] = $8; ourproc[key] = $9
              if ($10 != "" && $10 != "-" && $10 + 0 > peak) { peak = $10 + 0; peakat = $1 " " $2 " (" $3 ")" }
              if (!($1 in n)) order[++domains] = $1; n[$1]++; next }
  { peer[$3] = 1; if ($4 == "ok") { solved[$1, $3]++; if ($7 == "yes") ver[$1, $3]++ }
    if ($3 == "hyper-cpp" && $4 == "ok") cpp[$1 SUBSEP $2] = $6 }
  END {
    split("hyper-rb hyper-cpp shop3 shop3-hype", peers, " ")
    print "| domain | n | shopchimp | hyper-rb | hyper-cpp | shop3 | shop3-hype |"
    print "|---|---|---|---|---|---|---|"
    for (i = 1; i <= domains; i++) {
      d = order[i]; s = 0; v = 0
      for (k in ours) { split(k, kk, SUBSEP); if (kk[1] == d && ours[k] == "ok") { s++; if (ourver[k] == "yes") v++ } }
      tot += s; totv += v; totn += n[d]
      line = sprintf("| %s | %d | %d/%d", d, n[d], s, v)
      for (p = 1; p <= 4; p++) { line = line sprintf(" | %d/%d", solved[d, peers[p]], ver[d, peers[p]]); ptot[p] += solved[d, peers[p]]; pver[p] += ver[d, peers[p]] }
      print line " |"
    }
    line = sprintf("| total | %d | %d/%d", totn, tot, totv)
    for (p = 1; p <= 4; p++) line = line sprintf(" | %d/%d", ptot[p], pver[p])
    print line " |"
    ratios("wall time", ourms)
    ratios("in-process time (read+compile+search)", ourin)
    ratios("in-process CPU time (read+compile+search)", ourcpu)
    ratios("whole-process CPU time (user+system)", ourproc)
    if (peak > 0) printf "\nlargest peak resident memory: %.0f MB, %s\n", peak / 1024, peakat
  }
  # Ratios ours/hyper-cpp over the problems both solve (and that have our time).
  function ratios(what, t,    k, m, r, i, j, x, med) {
    m = 0
    for (k in ours) if (ours[k] == "ok" && (k in cpp) && cpp[k] > 0 && t[k] != "" && t[k] != "-") r[++m] = t[k] / cpp[k]
    if (m == 0) return
    # insertion sort: m is at most 98
    for (i = 2; i <= m; i++) { x = r[i]; j = i - 1; while (j > 0 && r[j] > x) { r[j + 1] = r[j]; j-- } r[j + 1] = x }
    med = (m % 2) ? r[(m + 1) / 2] : (r[m / 2] + r[m / 2 + 1]) / 2
    printf "\nshopchimp/hyper-cpp %s on the %d problems both solve: median ratio %.2f, best %.2f, worst %.2f\n", what, m, med, r[1], r[m]
  }' "$1" "$2"

#!/usr/bin/env bash
# pipelines/blocking/compare.py on two made-up maps: it pairs only finished
# runs of the same wall, eps_cc, Pe and seed, and its summary numbers are the
# ones worked out by hand here; maps with nothing in common are refused.
set -euo pipefail
compare=$1
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
fail() { echo "check_blocking_compare: $*" >&2; exit 1; }
# runs.csv FILE ROW...: a runs.csv with the columns compare.py reads
runs_csv() { local f=$1; shift; printf '%s\n' "run,status,wall,eps_cc,peclet,seed,outcome,final_k_over_k0" "$@" > "$f"; }
runs_csv "$work/a.csv" "a1,finished,sticky,5,1,1,wall layer,0.80" "a2,finished,sticky,5,1,2,wall layer,0.60" \
  "a3,finished,sticky,5,2,1,no deposit,0.95" "a4,running,sticky_sliding,10,1,1,wall layer,0.50"
runs_csv "$work/b.csv" "b1,finished,sticky,5,1,1,wall layer,0.70" "b2,finished,sticky,5,1,2,wall layer,0.70" \
  "b3,finished,sticky,5,2,1,wall layer,0.85" "b4,finished,sticky_sliding,10,1,1,wall layer,0.40"
python3 "$compare" --a "$work/a.csv" --b "$work/b.csv" > "$work/out.md" || fail "compare.py failed"
# differences +0.10, -0.10, +0.10; seed spread 0.2 (a) and 0 (b); r = 0.025 / sqrt(0.061667 * 0.015)
for line in "runs in both maps: 3; outcome classes agree in 2 of 3" \
            "mean +0.033 (bias), mean |difference| 0.100, largest |difference| 0.100" \
            "correlation of final k/k0 over the runs: 0.82" \
            "0.200 in quick (1 cells), 0.000 in default (1 cells)" \
            "| sticky | 5 | 2 | 1 | no deposit | wall layer | 0.950 | 0.850 | +0.100 |"; do
  grep -qF -- "$line" "$work/out.md" || fail "output lacks '$line':"$'\n'"$(cat "$work/out.md")"
done
grep -q "sticky_sliding" "$work/out.md" && fail "a running run was paired"
runs_csv "$work/c.csv" "x,finished,sticky,20,10,1,wall layer,0.5"
if python3 "$compare" --a "$work/a.csv" --b "$work/c.csv" 2> "$work/err"; then fail "maps with no run in common were accepted"; fi
grep -q "no finished run in common" "$work/err" || fail "no-common message: $(cat "$work/err")"
echo "check_blocking_compare: ok"

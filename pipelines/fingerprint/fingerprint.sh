#!/usr/bin/env bash
# Fingerprints of a few small runs: the digest of the final state (clogsim
# inspect) and a hash of timeseries.csv (its original columns) and
# coverage.csv without their '#' header lines (which name the revision). A change that must not move numbers
# (a refactor, a faster kernel that keeps the order of sums) leaves every
# line identical:
#   pipelines/fingerprint/fingerprint.sh > before.txt   (on the old revision)
#   pipelines/fingerprint/fingerprint.sh --check before.txt
# Usage: fingerprint.sh [--clogsim PATH] [--work DIR] [--threads N] [--check FILE]
# Takes about half a minute on 2 cores. Bitwise identity is expected on one
# machine; another CPU or libm may round differently, so keep the reference
# fingerprints of the machine you compare on. The runs are short: with
# -march=native the compiler fuses multiply-adds where it inlines, so a change
# that moves code between functions can round a rare event differently (one
# wall crossing in 7e8 particle-steps, measured) and still pass here.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
clogsim="$here/../../build/clogsim"
work=""
threads=2
check=""
while [ $# -gt 0 ]; do
  case "$1" in
    --clogsim) clogsim="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --check) check="$2"; shift 2 ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) echo "fingerprint.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[ -x "$clogsim" ] || { echo "fingerprint.sh: no clogsim at $clogsim (build first)" >&2; exit 2; }
if [ -z "$work" ]; then work=$(mktemp -d); trap 'rm -rf "$work"' EXIT; fi
mkdir -p "$work"

common=(-t "$threads" --set output.vtk_interval=100 --set output.field_sample_interval=10
        --set output.interval=20 --set output.checkpoint_interval=100 -q --overwrite)
solvent=(--set box.lx=30 --set box.ly=60 --set solvent.body_force=0.002)
colloids=(--set box.lx=40 --set box.ly=80 --set colloids.count=12 --set solvent.body_force=0.004
          --set colloids.eps_cc=20)

run() {  # name, args...
  local name=$1; shift
  "$clogsim" run "${common[@]}" -o "$work/$name" "$@"
}
run srd_walls "${solvent[@]}" --set run.steps=400
run srd_periodic "${solvent[@]}" --set box.x_boundary=periodic --set solvent.body_force=0 --set run.steps=300
run sticky "${colloids[@]}" --set colloids.wall=sticky --set run.steps=300
run coated "${colloids[@]}" --set colloids.wall=coated --set colloids.eps_cc=5 --set run.steps=300
run repulsive_reference "${colloids[@]}" --set colloids.wall=repulsive --set flow.k0=reference \
    --set flow.k0_steps=200 --set run.steps=200
# A sticky run stopped at step 150 and continued to 300 from its checkpoint.
run restarted "${colloids[@]}" --set colloids.wall=sticky --set run.steps=150
"$clogsim" run --restart "$work/restarted" -t "$threads" --set run.steps=300 -q

# The time series by column name, the columns these fingerprints were first
# taken with: a new column (a new observable) leaves the fingerprint alone,
# a changed number in an old one does not.
series_columns() {
  awk -F, 'NR == 1 { n = split("step,time,time_h,mean_vx,mean_vy,flux,k_over_k0,temperature,px,py," \
                               "kinetic_energy,deposited,free,largest_cluster,blocked,detachments", want, ",")
                   for (i = 1; i <= NF; ++i) col[$i] = i }
           { line = ""; for (k = 1; k <= n; ++k) if (want[k] in col) line = line (k > 1 ? "," : "") $(col[want[k]])
             print line }'
}

out=$(mktemp)
for name in srd_walls srd_periodic sticky coated repulsive_reference restarted; do
  d="$work/$name"
  digest=$("$clogsim" inspect "$d" | sed -n 's/^state digest: //p')
  series=$(grep -v '^#' "$d/timeseries.csv" | series_columns | sha256sum | cut -c1-16)
  cov="-"
  [ -f "$d/coverage.csv" ] && cov=$(grep -v '^#' "$d/coverage.csv" | sha256sum | cut -c1-16)
  printf '%-20s state %s  timeseries %s  coverage %s\n' "$name" "$digest" "$series" "$cov" >> "$out"
done
cat "$out"
if [ -n "$check" ]; then
  if diff -u "$check" "$out"; then echo "fingerprint.sh: all fingerprints identical"; else
    echo "fingerprint.sh: fingerprints differ from $check" >&2; rm -f "$out"; exit 1; fi
fi
rm -f "$out"

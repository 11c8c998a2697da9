#!/usr/bin/env bash
# The blocking map: when does a capillary block? eps_cc = 5, 10, 20 kT x flow
# Peclet number 1, 2, 5, 10 x two seeds, for each reading of the sticky wall
# (immobilised, sliding): 48 runs. The two readings run side by side, one
# core each (one thread per run is the most work per core on 2 cores).
# Resumable: run it again after a stop and finished runs are skipped, a
# stopped run continues from its checkpoint (clogsim study).
#   pipelines/blocking/run.sh            # 50 x 100, discs of diameter 2: 2.4 hours on 2 cores
#   pipelines/blocking/run.sh --quick    # 50 x 25, discs of diameter 2: a first look, 38 minutes
#   pipelines/blocking/run.sh --large    # 75 x 150, discs of diameter 3 (the study's): about a day
# Every box keeps the study's width / diameter of 25.
# The runs measured before are kept in pipelines/blocking/results/ (each
# run's config.toml, units.toml, summary.txt and timeseries.csv: what the
# study needs to skip it and the report to classify it); run.sh copies them
# into the output folder first, so only the missing runs are run.
#   --fresh      run every run again (ignore results/)
#   --keep       after the runs, copy every finished run's four files into results/
#   --keep-only  only that, for the runs already in the output folder
# Options: --clogsim PATH (default build/clogsim), -o DIR (default out/),
#          --results DIR (default pipelines/blocking/results).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
clogsim="$here/../../build/clogsim"
out="out"
prefix=""
results="$here/results"
fresh=0
keep=0
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) prefix="quick_"; shift ;;
    --large) prefix="large_"; shift ;;
    --clogsim) clogsim="$2"; shift 2 ;;
    -o) out="$2"; shift 2 ;;
    --fresh) fresh=1; shift ;;
    --results) results="$2"; shift 2 ;;
    --keep) keep=1; shift ;;
    --keep-only) keep=2; shift ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[ -x "$clogsim" ] || { echo "run.sh: no clogsim at $clogsim (build it first)" >&2; exit 2; }
kept_files=(config.toml units.toml summary.txt timeseries.csv)
# copy_finished FROM TO CLOBBER: the four files of every finished run folder
# (one with summary.txt) of FROM into TO; CLOBBER=0 leaves a run TO has alone.
# Prints how many runs it copied.
copy_finished() {
  local from=$1 to=$2 clobber=$3 n=0 run name f
  for run in "$from"/*/; do
    [ -f "$run/summary.txt" ] || continue
    name=$(basename "$run")
    [ "$clobber" -eq 0 ] && [ -e "$to/$name" ] && continue
    mkdir -p "$to/$name"
    for f in "${kept_files[@]}"; do [ -f "$run/$f" ] && cp "$run/$f" "$to/$name/"; done
    n=$((n + 1))
  done
  echo "$n"
}
keep_finished() {
  local reading n
  for reading in immobilised sliding; do
    [ -d "$out/blocking_${prefix}${reading}" ] || continue
    n=$(copy_finished "$out/blocking_${prefix}${reading}" "$results/${prefix}${reading}" 1)
    echo "run.sh: $reading: $n finished runs kept in $results/${prefix}${reading}"
  done
}
if [ "$keep" -eq 2 ]; then keep_finished; exit 0; fi
if [ "$fresh" -eq 0 ]; then
  for reading in immobilised sliding; do
    kept="$results/${prefix}${reading}"
    [ -d "$kept" ] || continue
    n=$(copy_finished "$kept" "$out/blocking_${prefix}${reading}" 0)
    if [ "$n" -gt 0 ]; then echo "run.sh: $reading: $n runs measured before, from $kept (--fresh runs them again)"; fi
  done
fi
start=$(date +%s)
pids=()
trap 'kill -TERM "${pids[@]}" 2>/dev/null; wait; exit 143' INT TERM
for reading in immobilised sliding; do
  "$clogsim" study "$here/${prefix}${reading}.toml" -o "$out/blocking_${prefix}${reading}" \
    2> >(sed -u "s/^/[$reading] /" >&2) &
  pids+=($!)
done
status=0
for p in "${pids[@]}"; do wait "$p" || status=$?; done
if [ "$keep" -eq 1 ]; then keep_finished; fi
[ "$status" -eq 0 ] || { echo "run.sh: a study stopped (exit $status); run again to continue" >&2; exit "$status"; }
echo "blocking map: both studies done in $(( ($(date +%s) - start) / 60 )) min -> $out/blocking_${prefix}{immobilised,sliding}"

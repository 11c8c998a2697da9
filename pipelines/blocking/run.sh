#!/usr/bin/env bash
# The blocking map: when does a capillary block? eps_cc = 5, 10, 20 kT x flow
# Peclet number 1, 2, 5, 10 x two seeds, for each reading of the sticky wall
# (immobilised, sliding): 48 runs. The two readings run side by side, one
# core each (one thread per run is the most work per core on 2 cores).
# Resumable: run it again after a stop and finished runs are skipped, a
# stopped run continues from its checkpoint (clogsim study).
#   pipelines/blocking/run.sh            # the map's box, 75 x 150: a few hours on 2 cores
#   pipelines/blocking/run.sh --quick    # 50 x 100 with discs of diameter 2 (width/diameter 25)
# Options: --clogsim PATH (default build/clogsim), -o DIR (default out/).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
clogsim="$here/../../build/clogsim"
out="out"
prefix=""
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) prefix="quick_"; shift ;;
    --clogsim) clogsim="$2"; shift 2 ;;
    -o) out="$2"; shift 2 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[ -x "$clogsim" ] || { echo "run.sh: no clogsim at $clogsim (build it first)" >&2; exit 2; }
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
[ "$status" -eq 0 ] || { echo "run.sh: a study stopped (exit $status); run again to continue" >&2; exit "$status"; }
echo "blocking map: both studies done in $(( ($(date +%s) - start) / 60 )) min -> $out/blocking_${prefix}{immobilised,sliding}"

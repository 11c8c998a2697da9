#!/bin/sh
# The default job (README): a deposition run of the default capillary, then
# its plots, frames and movie. Everything lands in one run folder (default
# out/deposition) that ParaView opens: fields.pvd, colloids.pvd, deposits.pvd.
#   pipelines/deposition/run.sh [OUT_DIR] [RUN OPTIONS...]
# e.g. pipelines/deposition/run.sh out/sliding --set colloids.wall=sticky_sliding
set -e
cd "$(dirname "$0")/../.."
OUT=${1:-out/deposition}
[ $# -gt 0 ] && shift
CLOGSIM=./build/clogsim
$CLOGSIM run --config pipelines/deposition/deposition.toml --output "$OUT" --overwrite --progress "$@"
$CLOGSIM plot series "$OUT" --x time_h --y k_over_k0 -o "$OUT/k_over_k0.png"
$CLOGSIM plot series "$OUT" --x time_h --y deposited --y largest_cluster -o "$OUT/deposits.png"
$CLOGSIM render "$OUT" --view flow -o "$OUT/flow.png"
$CLOGSIM render "$OUT" --view microscope -o "$OUT/microscope.png"
$CLOGSIM render "$OUT" --view deposits -o "$OUT/deposit_map.png"
$CLOGSIM render "$OUT" --view montage -o "$OUT/montage.png"
$CLOGSIM render "$OUT" --view microscope --all
$CLOGSIM movie "$OUT/frames_microscope" -o "$OUT/movie.mp4"
echo "run folder: $OUT (open $OUT/*.pvd in ParaView; movie $OUT/movie.mp4; plots $OUT/*.png)"

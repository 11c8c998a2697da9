#!/bin/sh
# The 3-D slot end to end (README, "The 3-D slot"): the default slot with its
# spheres (slot.toml, 30 x 180 x 12, 648,000 particles, 150 spheres), then
# its plots, views and a movie. Everything lands in one run folder (default
# out/slot3d) that ParaView opens: fields.pvd (3-D cells), spheres.pvd.
#   pipelines/slot3d/run.sh [OUT_DIR] [RUN OPTIONS...]
# e.g. pipelines/slot3d/run.sh out/slot3d_short --set run.steps=1000
set -e
cd "$(dirname "$0")/../.."
OUT=${1:-out/slot3d}
[ $# -gt 0 ] && shift
CLOGSIM=./build/clogsim
$CLOGSIM run --config pipelines/slot3d/slot.toml --output "$OUT" --overwrite --progress "$@"
$CLOGSIM plot series "$OUT" --y k_over_k0 -o "$OUT/k_over_k0.png"
$CLOGSIM plot series "$OUT" --y deposited --y on_wall --y largest_cluster -o "$OUT/deposits.png"
$CLOGSIM render "$OUT" --view perspective -o "$OUT/perspective.png"
$CLOGSIM render "$OUT" --view flow -o "$OUT/flow.png"
$CLOGSIM render "$OUT" --view microscope -o "$OUT/microscope.png"
$CLOGSIM render "$OUT" --view deposits -o "$OUT/deposit_map.png"
$CLOGSIM render "$OUT" --view perspective --all
$CLOGSIM movie "$OUT/frames_perspective" -o "$OUT/movie.mp4"
echo "run folder: $OUT (open $OUT/fields.pvd and $OUT/spheres.pvd in ParaView; movie $OUT/movie.mp4; plots $OUT/*.png)"

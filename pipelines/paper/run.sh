#!/usr/bin/env bash
# The simulation section of the study (Boek et al. 2008) in one command, then
# its report (clogsim report) with the reconstructed laboratory log overlaid:
#   * sticky walls, eps_cc = 2, 5, 10, 20 kT, each at four pressure gradients
#     (flow Peclet numbers 1.25, 2.5, 5 and 10 of the clean channel): the
#     stickiness sweep (Pe 5) and the Darcy curves in one set of 16 runs;
#   * coated walls: eps_cc = 5 kT at Pe 10, 10 kT at Pe 5 and at Pe 10;
# 19 runs of the study's capillary (pipelines/study/base.toml: 75 x 450,
# 191 discs, calibrated to physical hours by pipelines/study/calibration.toml).
#
#   pipelines/paper/run.sh [--length short|paper|smoke] [--out DIR] [--dry-run]
#
#   short  40,000 collisions a run (4e5 MD steps, 3.5 physical hours): about
#          40 min on 2 idle cores (350 collisions/s), about 5 h on 2 busy ones;
#   paper  1e6 collisions a run (1e7 MD steps, 87 physical hours), the paper's
#          length: about 15 h on 2 idle cores (0.8 h a run);
#   smoke  the same 19 runs on a 20 x 60 capillary with 12 discs, 600
#          collisions each: checks the pipeline in a minute or two, no physics.
# Output: out/paper/<length>/ (or --out): runs/<run>/ (one clogsim run folder
# each, with movie.mp4), report/index.html. Resumable: run the same command
# again after a stop (Ctrl-C stops the running case with a checkpoint); k0,
# finished runs and their movies are kept, a stopped run continues from its
# checkpoint (clogsim study).
#
# k0 of k/k0 is the clean channel's mean velocity at the same gradient. It
# does not depend on the wall or the well, so it is measured once, at Pe 5
# (clogsim measure k0: 2 slowest-mode lifetimes of relaxation, then 4 of
# averaging), and scaled in proportion to the gradient for the other Peclet
# numbers: the clean channel is Stokes flow, its flux linear in the gradient
# (pipelines/study/darcy_clean.toml measures slope 1.00 +- 0.03). Every run
# then takes flow.k0 = "given" and spends no time on a reference run.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
clogsim="${CLOGSIM:-$root/build/clogsim}"
length=short
out=""
dry=0
while [ $# -gt 0 ]; do
  case "$1" in
    --length) length="${2:-}"; shift 2 ;;
    --length=*) length="${1#--length=}"; shift ;;
    --out) out="${2:-}"; shift 2 ;;
    --dry-run) dry=1; shift ;;
    -h|--help) sed -n '2,32p' "$0"; exit 0 ;;
    *) echo "run.sh: error: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
[ -x "$clogsim" ] || { echo "run.sh: error: no clogsim at $clogsim (build it first: cmake -S . -B build && cmake --build build -j2)" >&2; exit 2; }

box=()
case "$length" in
  short) steps=40000; warmup=10000; interval=200; vtk=2000; ckpt=10000 ;;
  paper) steps=1000000; warmup=100000; interval=1000; vtk=20000; ckpt=50000 ;;
  smoke) steps=600; warmup=200; interval=50; vtk=100; ckpt=300
         box=("box.lx=20" "box.ly=60" "colloids.count=12" "colloids.area_fraction=0") ;;
  *) echo "run.sh: error: --length must be short, paper or smoke, not '$length'" >&2; exit 2 ;;
esac
out="${out:-out/paper/$length}"
runs=19
# Speed of the default system on 2 idle cores (README: 3,770 MD steps/s = 377 collisions/s;
# 350 leaves room for output and checkpoints). k0: 6 slowest-mode lifetimes = 50,400 steps.
awk -v s="$steps" -v n="$runs" -v len="$length" 'BEGIN {
  c = s * n + 50400; h = s * 0.1 * 3.1151125 / 3600;
  if (len == "smoke") printf "paper study (smoke): %d runs of %d collisions on a 20 x 60 capillary, a minute or two\n", n, s;
  else printf "paper study (%s): %d runs of %d collisions (%.3g MD steps, %.3g physical hours each) = %.3g collisions with k0;\n  about %.0f min on 2 idle cores at 350 collisions/s (%.2g h); a busy machine takes longer: the study prints its ETA after each run\n", len, n, s, 10 * s, h, c, c / 350 / 60, c / 350 / 3600 }'

[ "$dry" = 1 ] || mkdir -p "$out"
# ---- k0 of the clean channel at Pe 5, once ----
k0file="$out/k0_pe05.txt"
if [ ! -s "$k0file" ] && [ "$dry" = 0 ]; then
  echo "paper study: k0 of the clean channel at Pe 5 (clogsim measure k0)"
  sets=()
  for s in "${box[@]}"; do sets+=(--set "$s"); done
  "$clogsim" measure k0 -c pipelines/study/base.toml -c pipelines/study/calibration.toml \
    --set flow.peclet=5 "${sets[@]}" > "$k0file.tmp"
  mv "$k0file.tmp" "$k0file"
fi
# (a dry run before k0 is measured shows a placeholder)
k0=$( [ -s "$k0file" ] && sed -n 's/.*flow\.k0_value=\([0-9.eE+-]*\).*/\1/p' "$k0file" || echo 0.18)
[ -n "$k0" ] || { echo "run.sh: error: no k0 value in $k0file (delete it and run again)" >&2; exit 2; }
[ "$dry" = 0 ] && echo "paper study: k0(Pe 5) = $k0 a0/t0 ($k0file), scaled with the gradient"

# ---- the study file: 16 sticky runs (4 depths x 4 gradients), 3 coated ----
study="$out/paper.toml"
[ "$dry" = 1 ] && study=$(mktemp --suffix=.toml) && trap 'rm -f "$study"' EXIT
{
  echo "# Written by pipelines/paper/run.sh --length $length: the study's simulation section, 19 runs."
  echo "# k0 measured once at Pe 5 ($k0file) and scaled with the gradient."
  echo "[study]"
  echo "name = \"paper_$length\""
  echo "config = [\"$root/pipelines/study/base.toml\", \"$root/pipelines/study/calibration.toml\"]"
  printf 'set = ["run.steps=%s", "run.warmup=%s", "output.interval=%s", "output.vtk_interval=%s",\n' \
    "$steps" "$warmup" "$interval" "$vtk"
  printf '       "output.checkpoint_interval=%s", "flow.k0=given"' "$ckpt"
  for s in "${box[@]}"; do printf ', "%s"' "$s"; done
  echo "]"
  run() {  # name wall eps pe
    local k
    k=$(awk -v k="$k0" -v p="$4" 'BEGIN { printf "%.8g", k * p / 5 }')
    printf '\n[[run]]\nname = "%s"\nset = ["colloids.wall=%s", "colloids.eps_cc=%s", "flow.peclet=%s", "flow.k0_value=%s"]\n' \
      "$1" "$2" "$3" "$4" "$k"
  }
  for eps in 02 05 10 20; do
    for pe in 01.25 02.5 05 10; do
      run "sticky_eps${eps}_pe${pe}" sticky "$((10#$eps))" "$(echo "$pe" | sed 's/^0//')"
    done
  done
  run coated_eps05_pe10 coated 5 10
  run coated_eps10_pe05 coated 10 5
  run coated_eps10_pe10 coated 10 10
} > "$study.tmp"
mv "$study.tmp" "$study"

if [ "$dry" = 1 ]; then
  "$clogsim" study "$study" -o "$out/runs" --dry-run
  exit 0
fi

# ---- the runs (resumable), then a movie of each finished one ----
start=$(date +%s)
"$clogsim" study "$study" -o "$out/runs"
for dir in "$out"/runs/*/; do
  dir=${dir%/}
  [ -f "$dir/summary.txt" ] && [ ! -f "$dir/movie.mp4" ] || continue
  "$clogsim" render "$dir" --view microscope --all --width 960 --height 540 > /dev/null
  "$clogsim" movie "$dir/frames_microscope" -o "$dir/movie.mp4" --fps 8 -q > /dev/null
done

# ---- the report ----
"$clogsim" report "$out/runs" -o "$out/report" --title "The paper's simulation section ($length)" \
  --log pipelines/experiment/boek2008_10ulmin_reconstructed.csv
echo "paper study: $(( ($(date +%s) - start) / 60 )) min in this call; open $out/report/index.html"

#!/usr/bin/env bash
# The speed of an MPI run on this machine, in one go: the default 2-D system
# (75 x 450 cells, 5 per cell: 168,750 solvent particles) as
#   * one process, 2 OpenMP threads (clogsim run, floating sums: the default);
#   * one process, 2 threads, exact sums (what every MPI run computes);
#   * 2 MPI ranks x 1 thread (mpirun -np 2 clogsim run);
#   * LAMMPS fix srd on 2 MPI ranks (in.pure, periodic, no thermostat);
# each in the like-for-like box of in.pure (periodic, no thermostat) and, for
# clogsim, also the production box (walls, MBS thermostat). It prints M
# particle-steps/s, the ratio of 2 ranks to 1 rank x 2 threads, and of 2
# ranks to LAMMPS on 2 ranks. clogsim's figure is `clogsim run`'s own (all
# steps, outputs at their default intervals but the profile samples and the
# time series every 1000 steps, no VTK), so it includes the sums an MPI
# run reduces for its outputs.
#
# Then the default colloid system's MD steps/s, 1 rank x 2 threads and 2
# ranks x 1 thread (LAMMPS: pipelines/bench/compare_lammps_colloids.sh).
#
# With --3d: the 3-D fluid of in.pure3d (30 x 180 x 32 cells, 10 per cell:
# 1,728,000 particles), periodic without thermostat as in.pure3d and with
# walls in x and z and the MBS thermostat (the slot), the same layouts and
# LAMMPS on in.pure3d; then the default slot with its 150 spheres
# (pipelines/slot3d/slot.toml), MD steps/s on 1 rank x 2 threads and 2 ranks.
set -euo pipefail
shopt -s inherit_errexit

usage() {
  cat <<'USAGE'
Usage: pipelines/bench/compare_mpi.sh [--steps N] [--repeat R] [--3d]

  --steps N    steps per run (env NSTEPS, default 1000)
  --repeat R   keep the fastest of R runs of each case (env REPEAT, default 1)
  --3d         the 3-D fluid of in.pure3d instead of the 2-D system
  -h, --help   this text
Environment: CLOGSIM, CLOGSIM_LAMMPS_REF, LMP, MPIRUN, MPIRUN_FLAGS (as compare_lammps.sh).
USAGE
}

script_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo_root="$(cd "${script_dir}/../.." && pwd)"
script_name=compare_mpi.sh
# shellcheck source=bench_lib.sh
source "${script_dir}/bench_lib.sh"
nsteps="${NSTEPS:-1000}" repeat="${REPEAT:-1}" input=in.pure
while [[ $# -gt 0 ]]; do
  case "$1" in
    --steps) [[ $# -ge 2 ]] || die "--steps needs a value"; nsteps="$2"; shift 2 ;;
    --repeat) [[ $# -ge 2 ]] || die "--repeat needs a value"; repeat="$2"; shift 2 ;;
    --3d) input=in.pure3d; shift ;;
    -h|--help) usage; exit 0 ;;
    *) usage >&2; die "unknown argument: $1" ;;
  esac
done
[[ "$nsteps" =~ ^[1-9][0-9]*$ ]] || die "--steps must be a positive integer (got '$nsteps')"
[[ "$repeat" =~ ^[1-9][0-9]*$ ]] || die "--repeat must be a positive integer (got '$repeat')"
bench_setup "$repo_root" "$input"

bulk=(--set box.x_boundary='"periodic"' --set solvent.thermostat='"none"')
box=()
if [[ "$input" == in.pure3d ]]; then
  box=(--set box.lx=30 --set box.ly=180 --set box.lz=32 --set solvent.density=10)
  bulk+=(--set box.z_boundary='"periodic"')
fi
quiet=("${box[@]}" --set colloids.count=0 --set run.steps="$nsteps" --set run.warmup=0 --set output.vtk_interval=0
       --set output.interval=1000 --set output.sample_interval=1000 --set output.checkpoint_interval=0)

# clogsim_once LAYOUT MODE -> "<M particle-steps/s>"; LAYOUT 1x2, 1x2exact or 2x1; MODE bulk or walls.
clogsim_once() {
  local layout="$1" mode="$2" out="$work/clogsim.$1.$2.txt" cmd
  cmd=("$clogsim" run "${quiet[@]}" --overwrite -o "$work/run.$1.$2")
  [[ "$mode" == bulk ]] && cmd+=("${bulk[@]}")
  case "$layout" in
    1x2) cmd+=(--set run.threads=2) ;;
    1x2exact) cmd+=(--set run.threads=2 --set solvent.exact_sums=true) ;;
    2x1) cmd=("$mpirun" "${mpi_flags[@]}" -np 2 "${cmd[@]}" --set run.threads=1) ;;
  esac
  (cd "$work" && "${cmd[@]}") >"$out" 2>&1 </dev/null || { echo "command: ${cmd[*]}" >&2; fail_run "clogsim $layout $mode" "$out"; }
  # The 2-D run prints it; a 3-D run's summary.txt says it.
  cat "$out" "$work/run.$1.$2/summary.txt" 2>/dev/null | sed -n 's/.*(\([0-9.]*\) M particle-steps\/s).*/\1/p' | head -1 | grep . ||
    fail_run "clogsim $layout $mode" "$out" "no particle-steps/s in its output"
}

lammps_once() {
  local out="$work/lammps.txt"
  (cd "$work" && OMP_NUM_THREADS=1 "$mpirun" "${mpi_flags[@]}" -np 2 "$lmp" -in "$ref_dir/$input" -var SORTF 1000 \
    -var NSTEPS "$nsteps" -log none) >"$out" 2>&1 </dev/null || fail_run "LAMMPS (2 ranks)" "$out"
  local rate
  rate="$(lammps_loop_rate 2 "$nsteps" "$out")" || exit 1
  awk '{ printf "%.2f\n", $1 * $2 / 1e6 }' <<<"$rate"
}

best() {  # best KIND ARGS... : the largest of $repeat figures
  local b="" r i
  for ((i = 1; i <= repeat; i++)); do
    r="$("$@")" || exit 1
    if [[ -z "$b" ]] || awk -v a="$r" -v c="$b" 'BEGIN { exit !(a > c) }'; then b="$r"; fi
  done
  echo "$b"
}

if [[ "$input" == in.pure3d ]]; then
  echo "MPI speed, the 3-D fluid of in.pure3d (30 x 180 x 32, 1,728,000 particles), $nsteps steps per run, best of $repeat ($ncores cores)"
else
  echo "MPI speed, default 2-D system (168,750 solvent particles), $nsteps steps per run, best of $repeat ($ncores cores)"
fi
lmp2="$(best lammps_once)"
printf '  %-62s %8s M particle-steps/s\n' "LAMMPS fix srd, 2 MPI ranks ($input)" "$lmp2"
for mode in bulk walls; do
  label=$([[ "$mode" == bulk ]] && echo "periodic, no thermostat" || echo "walls + MBS thermostat")
  [[ "$input" == in.pure3d && "$mode" == walls ]] && label="walls in x and z + MBS thermostat"
  a="$(best clogsim_once 1x2 "$mode")"; b="$(best clogsim_once 1x2exact "$mode")"; c="$(best clogsim_once 2x1 "$mode")"
  printf '  %-62s %8s M particle-steps/s\n' "clogsim 1 rank x 2 threads, $label" "$a" \
    "clogsim 1 rank x 2 threads, exact sums, $label" "$b" "clogsim 2 ranks x 1 thread, $label" "$c"
  echo "  $label: 2 ranks / (1 rank x 2 threads) = $(ratio "$c" "$a")  (target >= 0.87); 2 ranks / exact-sum 1 rank = $(ratio "$c" "$b")"
  [[ "$mode" == bulk ]] && echo "  periodic, no thermostat: clogsim 2 ranks / LAMMPS 2 ranks = $(ratio "$c" "$lmp2")  (target >= 4)"
done
if [[ "$input" == in.pure3d ]]; then
  # The default slot with its 150 spheres (pipelines/slot3d/slot.toml: 30 x 180 x 12, sticky walls).
  slot_once() {  # LAYOUT -> "<MD steps/s>"
    local layout="$1" out="$work/slot.$1.txt" cmd
    cmd=("$clogsim" run -c "$repo_root/pipelines/slot3d/slot.toml" --set run.steps="$nsteps" --set output.vtk_interval=0
         --set output.checkpoint_interval=0 --overwrite -o "$work/slot.$1")
    case "$layout" in
      1x2) cmd+=(--set run.threads=2) ;;
      2x1) cmd=("$mpirun" "${mpi_flags[@]}" -np 2 "${cmd[@]}" --set run.threads=1) ;;
    esac
    (cd "$work" && "${cmd[@]}") >"$out" 2>&1 </dev/null || { echo "command: ${cmd[*]}" >&2; fail_run "clogsim slot $layout" "$out"; }
    # summary.txt: "... N steps in T s (...)"; 10 MD steps per collision step
    sed -n 's/.* \([0-9][0-9]*\) steps in \([0-9.]*\) s .*/\1 \2/p' "$work/slot.$1/summary.txt" |
      awk '$2 > 0 { printf "%.0f\n", $1 * 10 / $2; ok = 1 } END { exit !ok }' ||
      fail_run "clogsim slot $layout" "$out" "no timing in its summary.txt"
  }
  s1="$(best slot_once 1x2)"; s2="$(best slot_once 2x1)"
  printf '  %-62s %8s MD steps/s\n' "clogsim default slot, 150 spheres, 1 rank x 2 threads" "$s1" \
    "clogsim default slot, 150 spheres, 2 ranks x 1 thread" "$s2"
  echo "  slot with spheres: 2 ranks / (1 rank x 2 threads) = $(ratio "$s2" "$s1")"
  exit 0
fi
# The default colloid system (clogsim bench colloids'): area fraction 0.04, sticky walls, 10 MD steps per collision.
colloid_once() {  # LAYOUT -> "<MD steps/s>"
  local layout="$1" out="$work/colloids.$1.txt" cmd
  cmd=("$clogsim" run "${quiet[@]}" --set colloids.count=0 --set colloids.area_fraction=0.04 --set colloids.md_steps=10
       --overwrite -o "$work/colloids.$1")
  case "$layout" in
    1x2) cmd+=(--set run.threads=2) ;;
    2x1) cmd=("$mpirun" "${mpi_flags[@]}" -np 2 "${cmd[@]}" --set run.threads=1) ;;
  esac
  (cd "$work" && "${cmd[@]}") >"$out" 2>&1 </dev/null || { echo "command: ${cmd[*]}" >&2; fail_run "clogsim colloids $layout" "$out"; }
  run_md_rate "$work/colloids.$1/summary.txt" 10 || fail_run "clogsim colloids $layout" "$out" "no timing in its summary.txt"
}
m1="$(best colloid_once 1x2)"; m2="$(best colloid_once 2x1)"
printf '  %-62s %8s MD steps/s\n' "clogsim colloids (area fraction 0.04), 1 rank x 2 threads" "$m1" \
  "clogsim colloids, 2 ranks x 1 thread (forces reduced)" "$m2"
echo "  colloids: 2 ranks / (1 rank x 2 threads) = $(ratio "$m2" "$m1")"

#!/usr/bin/env bash
# Compare clogsim's SRD-MD colloid system with LAMMPS's `fix srd` on a
# comparable one: 75 x 450 cells of SRD fluid (5 per cell, dt_c 0.1), ~190
# discs of diameter 3 (4 %), walls in x, 10 MD steps per collision, 2 cores.
# LAMMPS couples by bounce-back (fix srd noslip), clogsim by the
# Padding-Louis potential: a reference point, not the same algorithm.
# clogsim is timed on the 2 cores both ways: 1 process x 2 threads (bench
# colloids) and, when built with MPI, 2 ranks x 1 thread (clogsim run).
#
# See pipelines/bench/README.md. Run with --help for the options.
set -euo pipefail
shopt -s inherit_errexit

usage() {
  cat <<'EOF2'
Usage: pipelines/bench/compare_lammps_colloids.sh [--nsrd N] [--repeat R]

  --nsrd N     timed SRD collisions per run, for both codes (env NSRD, default 300;
               LAMMPS: -var NSRD N with NMD 10, i.e. 10 N MD steps)
  --repeat R   run every case R times and keep the fastest (env REPEAT, default 1)
  -h, --help   this text

Environment:
  CLOGSIM            clogsim binary             (default <repo>/build/clogsim)
  CLOGSIM_LAMMPS_REF folder holding in.colloid  (default pipelines/bench/lammps)
  LMP, MPIRUN, MPIRUN_FLAGS   as for compare_lammps.sh
EOF2
}

script_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo_root="$(cd "${script_dir}/../.." && pwd)"
script_name=compare_lammps_colloids.sh
# shellcheck source=bench_lib.sh
source "${script_dir}/bench_lib.sh"

nsrd="${NSRD:-300}"
repeat="${REPEAT:-1}"
nmd=10
while [[ $# -gt 0 ]]; do
  case "$1" in
    --nsrd) [[ $# -ge 2 ]] || die "--nsrd needs a value"; nsrd="$2"; shift 2 ;;
    --nsrd=*) nsrd="${1#*=}"; shift ;;
    --repeat) [[ $# -ge 2 ]] || die "--repeat needs a value"; repeat="$2"; shift 2 ;;
    --repeat=*) repeat="${1#*=}"; shift ;;
    -h|--help) usage; exit 0 ;;
    *) usage >&2; die "unknown argument: $1" ;;
  esac
done
[[ "$nsrd" =~ ^[1-9][0-9]*$ ]] || die "--nsrd / NSRD must be a positive integer (got '$nsrd')"
[[ "$repeat" =~ ^[1-9][0-9]*$ ]] || die "--repeat / REPEAT must be a positive integer (got '$repeat')"

bench_setup "$repo_root" in.colloid
[[ -r "$ref_dir/big190.inc" ]] || die "LAMMPS reference input missing: $ref_dir/big190.inc (included by in.colloid)"

# lammps_once -> "<MD steps/s> <atoms>"
lammps_once() {
  local out="$work/lammps.colloid.txt"
  local cmd=("$mpirun" "${mpi_flags[@]}" -np 2 "$lmp" -in in.colloid -var WALLS 1 -var NMD "$nmd"
             -var NSRD "$nsrd" -log none)
  # in.colloid includes big190.inc by a relative path: run in a scratch copy of
  # the two inputs so nothing is written next to the reference.
  cp "$ref_dir/in.colloid" "$ref_dir/big190.inc" "$work/"
  if ! (cd "$work" && OMP_NUM_THREADS=1 "${cmd[@]}") >"$out" 2>&1; then
    echo "command: ${cmd[*]}" >&2
    fail_run "LAMMPS (2 MPI ranks)" "$out"
  fi
  lammps_loop_rate 2 $((nsrd * nmd)) "$out"
}

# clogsim_once -> "<MD steps/s> <solvent + colloids>"
clogsim_once() {
  local out="$work/clogsim.colloids.txt"
  local cmd=("$clogsim" bench colloids --threads 2 --steps "$nsrd" --warmup 50 --set colloids.md_steps="$nmd")
  if ! "${cmd[@]}" >"$out" 2>&1; then
    echo "command: ${cmd[*]}" >&2
    fail_run "clogsim (2 threads)" "$out"
  fi
  awk '
      /^MD steps\/s:/      { mds = $3 }
      /^bench colloids:/   { for (i = 1; i < NF; i++) { if ($(i + 1) == "solvent") s = $i; if ($(i + 1) ~ /^colloids/) c = $i } }
      END {
        if (mds == "") { print "clogsim printed no MD steps/s line" > "/dev/stderr"; exit 2 }
        printf "%.1f %d\n", mds, s + c
      }' "$out" || fail_run "clogsim (2 threads)" "$out" "could not read its speed lines"
}

# clogsim_ranks_once -> "<MD steps/s>" (or "n/a"): the same system
# run on 2 MPI ranks x 1 thread (each rank the MD of its own near solvent, the
# colloids' force sums added over the ranks), timed by the run's summary.txt
# over 4 N collisions (its timing includes the first steps' page faults and
# MPI's start, which a bench leaves out as warm-up: a longer run makes them small).
# Prints "n/a" when the binary has no MPI (the run then says nothing of ranks).
clogsim_ranks_once() {
  local out="$work/clogsim.colloids.2ranks.txt" dir="$work/colloids.2ranks"
  local cmd=("$mpirun" "${mpi_flags[@]}" -np 2 "$clogsim" run --set colloids.count=0 --set colloids.area_fraction=0.04
             --set colloids.md_steps="$nmd" --set run.steps=$((4 * nsrd)) --set run.threads=1 --set output.vtk_interval=0
             --set output.interval=1000 --set output.sample_interval=1000 --set output.checkpoint_interval=0
             --overwrite -o "$dir")
  if ! (cd "$work" && "${cmd[@]}") >"$out" 2>&1 </dev/null; then
    echo "command: ${cmd[*]}" >&2
    fail_run "clogsim (2 MPI ranks)" "$out"
  fi
  if ! grep -q '^MPI: 2 ranks' "$out"; then
    echo "n/a"
    return
  fi
  run_md_rate "$dir/summary.txt" "$nmd" || fail_run "clogsim (2 MPI ranks)" "$out" "no timing in its summary.txt"
}

best_of() {
  local kind="$1" i result best=""
  for ((i = 1; i <= repeat; i++)); do
    result="$("$kind")" || exit 1
    if [[ -z "$best" ]] || awk -v a="$result" -v b="$best" 'BEGIN { split(a, x, " "); split(b, y, " "); exit !(x[1] > y[1]) }'; then
      best="$result"
    fi
  done
  echo "$best"
}

echo "clogsim vs LAMMPS fix srd with colloids: $nsrd collisions x $nmd MD steps per run, 2 cores, best of $repeat"
echo "  clogsim: $clogsim bench colloids --threads 2 (Padding-Louis coupling, sticky walls),"
echo "           and the same system in 'clogsim run' on 2 MPI ranks x 1 thread"
echo "  LAMMPS:  $mpirun ${mpi_flags[*]:-} -np 2 $(command -v "$lmp") -in in.colloid -var WALLS 1 -var NMD $nmd -var NSRD $nsrd"
echo "           (bounce-back coupling; input from $ref_dir)"
lmp2="$(best_of lammps_once)"
cs2="$(best_of clogsim_once)"
csr="$(best_of clogsim_ranks_once)"
read -r lmps lmpn <<<"$lmp2"
read -r csps csn <<<"$cs2"
read -r csrps _ <<<"$csr"
echo
printf '%-40s %12s %14s %18s\n' "" "MD steps/s" "particles" "1e7 MD steps (h)"
printf '%-40s %12s %14s %18s\n' "LAMMPS fix srd, 2 MPI ranks" "$lmps" "$lmpn" "$(awk -v s="$lmps" 'BEGIN { printf "%.2f", 1e7 / s / 3600 }')"
printf '%-40s %12s %14s %18s\n' "clogsim bench colloids, 2 threads" "$csps" "$csn" "$(awk -v s="$csps" 'BEGIN { printf "%.2f", 1e7 / s / 3600 }')"
if [[ "$csrps" == n/a ]]; then
  printf '%-40s %12s\n' "clogsim run, 2 MPI ranks x 1 thread" "n/a (this clogsim was built without MPI)"
else
  printf '%-40s %12s %14s %18s\n' "clogsim run, 2 MPI ranks x 1 thread" "$csrps" "$csn" "$(awk -v s="$csrps" 'BEGIN { printf "%.2f", 1e7 / s / 3600 }')"
fi
printf '%-40s %12s\n' "ratio clogsim/LAMMPS" "$(ratio "$csps" "$lmps")"
[[ "$csrps" == n/a ]] || printf '%-40s %12s\n' "ratio clogsim 2 ranks/LAMMPS" "$(ratio "$csrps" "$lmps")"

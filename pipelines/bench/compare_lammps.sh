#!/usr/bin/env bash
# Compare clogsim's SRD solvent speed with LAMMPS's `fix srd` on the same
# fluid (75 x 450 cells, 5 particles per cell, dt 0.1, random grid shift),
# on 1 core and on 2 cores, and print both figures and their ratio. With --3d,
# the same for the 3-D fluid of in.pure3d (30 x 180 x 32 cells, 10 per cell).
#
# See pipelines/bench/README.md. Run with --help for the options.
set -euo pipefail
shopt -s inherit_errexit  # let failures inside $(...) stop the script too

usage() {
  cat <<'EOF'
Usage: pipelines/bench/compare_lammps.sh [--steps N] [--repeat R] [--walls] [--3d]

  --steps N    timed steps per run, for both codes (env NSTEPS, default 1000)
  --repeat R   run every case R times and keep the fastest (env REPEAT, default 1)
  --walls      also time clogsim in its production setup (no-slip walls in x,
               MBS thermostat) as an extra, not like-for-like, row
               (with --3d: walls in x and z, the slot)
  --3d         the 3-D fluid: in.pure3d against clogsim's 3-D slot solver
               (box.lz = 32; 1.73 M particles)
  -h, --help   this text

Environment:
  CLOGSIM            clogsim binary            (default <repo>/build/clogsim)
  CLOGSIM_LAMMPS_REF folder holding in.pure    (default pipelines/bench/lammps)
  LMP                LAMMPS binary             (default lmp)
  MPIRUN             MPI launcher              (default mpirun)
  MPIRUN_FLAGS       extra launcher flags, split on spaces (e.g. "--oversubscribe")
EOF
}

script_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo_root="$(cd "${script_dir}/../.." && pwd)"
script_name=compare_lammps.sh
# shellcheck source=bench_lib.sh
source "${script_dir}/bench_lib.sh"

nsteps="${NSTEPS:-1000}"
repeat="${REPEAT:-1}"
walls=0
input=in.pure
box_args=()  # clogsim's box for the input (the default config is in.pure's)

while [[ $# -gt 0 ]]; do
  case "$1" in
    --steps) [[ $# -ge 2 ]] || die "--steps needs a value"; nsteps="$2"; shift 2 ;;
    --steps=*) nsteps="${1#*=}"; shift ;;
    --repeat) [[ $# -ge 2 ]] || die "--repeat needs a value"; repeat="$2"; shift 2 ;;
    --repeat=*) repeat="${1#*=}"; shift ;;
    --walls) walls=1; shift ;;
    --3d) input=in.pure3d
          box_args=(--set box.lx=30 --set box.ly=180 --set box.lz=32 --set solvent.density=10); shift ;;
    -h|--help) usage; exit 0 ;;
    *) usage >&2; die "unknown argument: $1" ;;
  esac
done

[[ "$nsteps" =~ ^[1-9][0-9]*$ ]] || die "--steps / NSTEPS must be a positive integer (got '$nsteps')"
[[ "$repeat" =~ ^[1-9][0-9]*$ ]] || die "--repeat / REPEAT must be a positive integer (got '$repeat')"

# ---- locate everything, fail early and clearly -------------------------------
bench_setup "$repo_root" "$input"

# ---- helpers --------------------------------------------------------------------
# lammps_once NP -> "<steps/s> <M particle-steps/s> <atoms>" from the last run.
lammps_once() {
  local np="$1" out="$work/lammps.np$1.txt"
  local cmd=("$lmp" -in "$ref_dir/$input" -var SORTF 1000 -var NSTEPS "$nsteps" -log none)
  if [[ "$np" -gt 1 ]]; then cmd=("$mpirun" "${mpi_flags[@]}" -np "$np" "${cmd[@]}"); fi
  # Run from a scratch folder so nothing is ever written next to the inputs.
  if ! (cd "$work" && OMP_NUM_THREADS=1 "${cmd[@]}") >"$out" 2>&1; then
    echo "command: ${cmd[*]}" >&2
    fail_run "LAMMPS ($np process(es))" "$out"
  fi
  local rate
  rate="$(lammps_loop_rate "$np" "$nsteps" "$out")" || exit 1
  awk '{ printf "%.1f %.1f %d\n", $1, $1 * $2 / 1e6, $2 }' <<<"$rate"
}

# clogsim_once THREADS MODE -> "<steps/s> <M particle-steps/s> <particles>"
# MODE: bulk  = periodic box, no thermostat (like in.pure)
#       walls = the default production setup (walls in x, MBS thermostat)
clogsim_once() {
  local threads="$1" mode="$2" out="$work/clogsim.$2.t$1.txt"
  local cmd=("$clogsim" bench srd --threads "$threads" --steps "$nsteps" --warmup 100 "${box_args[@]}")
  if [[ "$mode" == bulk ]]; then
    cmd+=(--set box.x_boundary=periodic --set solvent.thermostat=none)
    if [[ "$input" == in.pure3d ]]; then cmd+=(--set box.z_boundary=periodic); fi
  fi
  if ! "${cmd[@]}" >"$out" 2>&1; then
    echo "command: ${cmd[*]}" >&2
    fail_run "clogsim ($threads thread(s), $mode)" "$out"
  fi
  awk -v want="$threads" '
      /^SRD steps\/s:/        { sps = $3 }
      /^particle-steps\/s:/   { mps = $2 }
      /^threads:/             { thr = $2 }
      /^bench srd/           { for (i = 1; i < NF; i++) if ($(i + 1) ~ /^particles/) n = $i }
      END {
        if (sps == "" || mps == "") { print "clogsim printed no speed lines" > "/dev/stderr"; exit 2 }
        if (thr != "" && thr != want) { printf "clogsim used %s threads, expected %s\n", thr, want > "/dev/stderr"; exit 2 }
        printf "%.1f %.1f %s\n", sps, mps, (n == "" ? "?" : n)
      }' "$out" || fail_run "clogsim ($threads thread(s), $mode)" "$out" "could not read its speed lines"
}

# best_of KIND ARGS... -> the fastest of $repeat runs (by particle-steps/s).
best_of() {
  local kind="$1"; shift
  local i result best=""
  for ((i = 1; i <= repeat; i++)); do
    result="$("$kind" "$@")" || exit 1
    if [[ -z "$best" ]] || awk -v a="$result" -v b="$best" 'BEGIN { split(a, x, " "); split(b, y, " "); exit !(x[2] > y[2]) }'; then
      best="$result"
    fi
  done
  echo "$best"
}

report() {  # report LABEL "<steps/s> <Mps> <n>"
  local label="$1" sps mps n
  read -r sps mps n <<<"$2"
  printf '  %-38s %8s steps/s  %8s M particle-steps/s  (%s particles)\n' "$label" "$sps" "$mps" "$n"
}


# ---- run ------------------------------------------------------------------------
echo "clogsim vs LAMMPS fix srd: $nsteps timed steps per run, best of $repeat"
echo "  clogsim: $clogsim"
echo "  LAMMPS:  $(command -v "$lmp"), input $ref_dir/$input (-var SORTF 1000)"
echo "  mpirun:  $mpirun ${mpi_flags[*]:-} -np 2   ($ncores cores seen)"
echo "  like-for-like clogsim line: ${box_args[*]:-} --set box.x_boundary=periodic --set solvent.thermostat=none$([[ "$input" == in.pure3d ]] && echo ' --set box.z_boundary=periodic')"
echo

lmp1="$(best_of lammps_once 1)";       report "LAMMPS fix srd, 1 process" "$lmp1"
lmp2="$(best_of lammps_once 2)";       report "LAMMPS fix srd, 2 MPI ranks" "$lmp2"
cs1="$(best_of clogsim_once 1 bulk)";  report "clogsim periodic/no thermostat, 1 thr" "$cs1"
cs2="$(best_of clogsim_once 2 bulk)";  report "clogsim periodic/no thermostat, 2 thr" "$cs2"
if [[ "$walls" -eq 1 ]]; then
  cw1="$(best_of clogsim_once 1 walls)"; report "clogsim walls + MBS, 1 thread" "$cw1"
  cw2="$(best_of clogsim_once 2 walls)"; report "clogsim walls + MBS, 2 threads" "$cw2"
fi

mps() { read -r _ m _ <<<"$1"; echo "$m"; }
count() { read -r _ _ c <<<"$1"; echo "$c"; }
if [[ "$(count "$lmp1")" != "$(count "$cs1")" ]]; then
  echo "warning: particle counts differ (LAMMPS $(count "$lmp1"), clogsim $(count "$cs1"))" >&2
fi

echo
printf '%-36s %12s %12s\n' "M particle-steps/s" "1 core" "2 cores"
printf '%-36s %12s %12s\n' "LAMMPS fix srd" "$(mps "$lmp1")" "$(mps "$lmp2")"
printf '%-36s %12s %12s\n' "clogsim (periodic, no thermostat)" "$(mps "$cs1")" "$(mps "$cs2")"
if [[ "$walls" -eq 1 ]]; then
  printf '%-36s %12s %12s\n' "clogsim (walls, MBS thermostat)" "$(mps "$cw1")" "$(mps "$cw2")"
fi
printf '%-36s %12s %12s\n' "ratio clogsim/LAMMPS" \
  "$(ratio "$(mps "$cs1")" "$(mps "$lmp1")")" "$(ratio "$(mps "$cs2")" "$(mps "$lmp2")")"
if [[ "$walls" -eq 1 ]]; then
  printf '%-36s %12s %12s\n' "ratio clogsim walls/LAMMPS" \
    "$(ratio "$(mps "$cw1")" "$(mps "$lmp1")")" "$(ratio "$(mps "$cw2")" "$(mps "$lmp2")")"
fi

# Shared helpers of the LAMMPS comparison scripts (sourced, not run).
# The sourcing script sets `script_name` first; after `bench_setup` the
# variables clogsim, ref_dir, lmp, mpirun, ncores, work and the array
# mpi_flags are set and a scratch folder is removed on exit.

die() {
  echo "${script_name}: error: $*" >&2
  exit 1
}

# fail_run WHAT OUTFILE [REASON]: show the tail of a run's output and stop.
fail_run() {
  local what="$1" out="$2" reason="${3:-the command failed}"
  echo "---- last lines printed by $what ----" >&2
  tail -n 25 "$out" >&2 || true
  echo "----" >&2
  die "$what: $reason"
}

# bench_setup REPO_ROOT REFERENCE_INPUT: locate everything, fail early and clearly.
bench_setup() {
  local repo_root="$1" input="$2"
  clogsim="${CLOGSIM:-${repo_root}/build/clogsim}"
  ref_dir="${CLOGSIM_LAMMPS_REF:-${repo_root}/pipelines/bench/lammps}"
  lmp="${LMP:-lmp}"
  mpirun="${MPIRUN:-mpirun}"
  [[ -x "$clogsim" ]] || die "clogsim binary not found or not executable: $clogsim
  (build it first, or point CLOGSIM at it)"
  [[ -d "$ref_dir" ]] || die "LAMMPS reference folder not found: $ref_dir
  (set CLOGSIM_LAMMPS_REF to the folder holding $input)"
  ref_dir="$(cd "$ref_dir" && pwd)"
  [[ -r "$ref_dir/$input" ]] || die "LAMMPS reference input missing: $ref_dir/$input"
  command -v "$lmp" >/dev/null 2>&1 || die "LAMMPS binary '$lmp' not found in PATH
  (Debian/Ubuntu: apt-get install lammps; or set LMP)"
  command -v "$mpirun" >/dev/null 2>&1 || die "MPI launcher '$mpirun' not found in PATH
  (Debian/Ubuntu: apt-get install openmpi-bin; or set MPIRUN)"

  # OpenMPI launcher flags: root needs --allow-run-as-root; a box with fewer
  # than 2 cores needs --oversubscribe to start 2 ranks.
  mpi_flags=()
  if [[ "$(id -u)" -eq 0 ]]; then mpi_flags+=(--allow-run-as-root); fi
  ncores="$(nproc 2>/dev/null || echo 1)"
  if [[ "$ncores" -lt 2 ]]; then mpi_flags+=(--oversubscribe); fi
  if [[ -n "${MPIRUN_FLAGS:-}" ]]; then
    local extra_flags
    read -r -a extra_flags <<<"$MPIRUN_FLAGS"
    mpi_flags+=("${extra_flags[@]}")
  fi
  # Containers often forbid the ptrace-based shared-memory copy; this keeps
  # OpenMPI from printing errors (or failing) there. Harmless elsewhere.
  export OMPI_MCA_btl_vader_single_copy_mechanism="${OMPI_MCA_btl_vader_single_copy_mechanism:-none}"

  work="$(mktemp -d)"
  trap 'rm -rf "$work"' EXIT
}

# lammps_loop_rate NP WANT_STEPS OUTFILE -> "<steps/s> <atoms>" from the last
# "Loop time of X on P procs for N steps with A atoms" line.
lammps_loop_rate() {
  local np="$1" want="$2" out="$3" line
  line="$(grep '^Loop time of' "$out" | tail -n 1 || true)"
  [[ -n "$line" ]] || fail_run "LAMMPS ($np process(es))" "$out" "no 'Loop time' line in its output"
  awk -v np="$np" -v want="$want" '{
      x = $4; p = $6; n = $9; a = $12
      if (p != np) { printf "LAMMPS ran on %s procs, expected %s (mpirun and lmp built for different MPIs?)\n", p, np > "/dev/stderr"; exit 2 }
      if (n != want) { printf "LAMMPS timed %s steps, expected %s\n", n, want > "/dev/stderr"; exit 2 }
      if (x <= 0) { print "LAMMPS loop time is not positive" > "/dev/stderr"; exit 2 }
      printf "%.1f %d\n", n / x, a
    }' <<<"$line" || fail_run "LAMMPS ($np process(es))" "$out" "unexpected timing line: $line"
}

# run_md_rate SUMMARY NMD -> MD steps/s of a 2-D clogsim run from its
# summary.txt line "steps: N  wall time: T s" (N collision steps of NMD MD
# steps each); non-zero status when the line is missing.
run_md_rate() {
  awk -v nmd="$2" '/^steps:/ { if ($5 > 0) { printf "%.0f\n", $2 * nmd / $5; ok = 1 } } END { exit !ok }' "$1"
}

ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "n/a" }'; }

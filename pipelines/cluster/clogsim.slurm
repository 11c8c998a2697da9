#!/bin/bash
# An MPI run of clogsim under Slurm: one rank per slab of the capillary, a
# few OpenMP threads per rank. Submit from the repository's top folder:
#   sbatch pipelines/cluster/clogsim.slurm capillary.toml
# (a 2-D capillary or a 3-D slot such as pipelines/slot3d/experiment.toml,
# with or without colloids; see README "Past one machine: MPI").
#
# Ranks x threads: the solvent is memory-bound, so a rank per NUMA domain
# (or per 4-8 cores) with that many threads is the usual best; each rank
# needs a slab of at least 2 rows (4 with walls and the mirror fill), so
# box.ly / ranks >= 4; a 3-D slot with the mirror fill also needs 8 rows
# outside each slab (past that, run.decomposition = "PyxPz" also splits the
# slot's depth: each z slab at least 2 cell layers). Colloids are replicated
# on every rank and their forces reduced; their own MD (pairs, walls) is
# serial on every rank: with many of them, fewer ranks with more threads.
# Keep the threads as --cpus-per-task.
#SBATCH --job-name=clogsim
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=8
#SBATCH --cpus-per-task=4
#SBATCH --time=12:00:00
#SBATCH --output=clogsim-%j.log
#SBATCH --signal=B:TERM@300
set -euo pipefail
config=${1:?usage: sbatch pipelines/cluster/clogsim.slurm CONFIG.toml [clogsim run options]}
shift
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
export OMP_PROC_BIND=close OMP_PLACES=cores
out=${CLOGSIM_OUT:-out/$(basename "$config" .toml)-$SLURM_JOB_ID}
# --signal above: Slurm sends SIGTERM 5 minutes before the time limit; srun
# passes it to every rank, which write one checkpoint and stop. Continue with
#   sbatch pipelines/cluster/clogsim.slurm "$config" --restart "$out"
# (the restart may use another number of nodes or ranks). The run folder
# must be on a file system every node sees: the ranks write each checkpoint
# into it together (MPI-IO).
if [[ " $* " == *" --restart "* ]]; then
  srun --cpu-bind=cores build/clogsim run "$@" &
else
  srun --cpu-bind=cores build/clogsim run "$config" -o "$out" "$@" &
fi
pid=$!
trap 'kill -TERM $pid' TERM
wait $pid || wait $pid

#!/usr/bin/env bash
# MPI runs of the 2-D solvent (tests/CMakeLists.txt runs this under CTest):
#   1. the same state, bit for bit, on 1, 2, 3 and 4 ranks (and 2 x 2 threads; walls, mirror fill,
#      thermostat, body force), and the same as one process with exact sums
#      and no sort; the run folders hold the same bytes (the timing summary
#      aside), but for the VTK fields, which 2 or more ranks write in pieces
#      (.pvti): ParaView reads them as the same grids with the same values;
#      a periodic box likewise; and the sticky colloid system (discs that
#      deposit on the walls) likewise;
#      in-run frames are the same images on 1 and 2 ranks; a run that stops
#      when settled stops at the same step on 1-3 ranks;
#   2. a 2-rank run continued on 3 ranks equals the straight run, its VTK
#      fields too (their partial sums cross the restart); also from a
#      checkpoint at a step with no output (the ranks write checkpoints
#      together, parallel HDF5);
#   3. faults: SIGTERM to mpirun stops every rank with a checkpoint that
#      continues the run exactly; SIGKILL of one rank leaves the last
#      checkpoint whole and the run restartable; an error on one rank stops
#      the job with its message (no hang); a full disk under a checkpoint
#      ends the job with the full-disk message and leaves the last one whole,
#      and under the ranks' VTK pieces with one full-disk line.
# Usage: tests/mpi/decomposition.sh CLOGSIM MPIRUN WORKDIR PVPYTHON
set -euo pipefail
[ $# = 4 ] || { echo "usage: $0 CLOGSIM MPIRUN WORKDIR PVPYTHON" >&2; exit 2; }
clogsim=$1 mpirun=$2 work=$3 pvpython=$4
here=$(cd "$(dirname "$0")" && pwd)
compare_runs=$here/../../pipelines/paraview/compare_runs.py
rm -rf "$work" && mkdir -p "$work" && cd "$work"
mpi=("$mpirun" --allow-run-as-root --oversubscribe)
exec < /dev/null  # mpirun forwards its standard input to rank 0: none here
base=(-q --set colloids.count=0 --set box.lx=16 --set box.ly=36 --set solvent.body_force=0.002
      --set run.steps=300 --set run.warmup=100 --set output.vtk_interval=100 --set output.checkpoint_interval=150)
# on_ranks PREFIX REF FILES ARGS...: runs ARGS on 1-4 ranks into PREFIX<n>/run; each
# ends in state REF, has the FILES (space-separated) of serial PREFIXs/run, and the
# folders of 2-4 ranks hold the bytes of the 1-rank one.
on_ranks() {
  local prefix=$1 want=$2 files=$3 n d f
  shift 3
  for n in 1 2 3 4; do
    mkdir -p $prefix$n && (cd $prefix$n && timeout 120 "${mpi[@]}" -np "$n" "$clogsim" run "$@" -o run)
    d=$(digest $prefix$n/run/checkpoints/checkpoint_000000000300.h5)
    echo "ranks $n: $d (one process, exact sums, no sort: $want)"
    [ "$d" = "$want" ] || fail "$n ranks end in state $d, one process in $want"
    for f in $files; do cmp -s ${prefix}s/run/$f $prefix$n/run/$f || fail "$f of $n ranks differs"; done
    [ "$n" = 1 ] || same_folder ${prefix}1/run $prefix$n/run
  done
  # One rank writes plain .vti files; more write a piece per rank and a .pvti.
  if [ -e ${prefix}1/run/fields.pvd ]; then
    grep -q 'fields_000000000100.vti"' ${prefix}1/run/fields.pvd || fail "1 rank: fields.pvd lists no .vti"
    grep -q 'fields_000000000100.pvti"' ${prefix}3/run/fields.pvd || fail "3 ranks: fields.pvd lists no .pvti"
    [ "$(ls ${prefix}3/run/fields/fields_000000000100_p*.vti | wc -l)" = 3 ] || fail "3 ranks: not 3 pieces"
  fi
}
exact=(--set solvent.exact_sums=true --set solvent.sort_interval=0)
# shellcheck source=common.sh
source "$here/common.sh"

echo "== 1. decomposition independence"
mkdir -p nps && (cd nps && "$clogsim" run "${base[@]}" "${exact[@]}" -o run)
ref=$(digest nps/run/checkpoints/checkpoint_000000000300.h5)
[ -n "$ref" ] || fail "no digest of the one-process run"
on_ranks np "$ref" "timeseries.csv profile.csv" "${base[@]}"
mkdir -p np2t2 && (cd np2t2 && OMP_WAIT_POLICY=passive timeout 120 "${mpi[@]}" -x OMP_WAIT_POLICY -np 2 "$clogsim" run \
  "${base[@]}" --set run.threads=2 -o run)
d=$(digest np2t2/run/checkpoints/checkpoint_000000000300.h5)
echo "2 ranks x 2 threads: $d"
[ "$d" = "$ref" ] || fail "2 ranks x 2 threads end in state $d, one process in $ref"
# A floating-sum run is a different state (the comparison can fail).
mkdir -p plain && (cd plain && "$clogsim" run "${base[@]}" -o run)
[ "$(digest plain/run/checkpoints/checkpoint_000000000300.h5)" != "$ref" ] || fail "floating sums gave the exact state"
periodic=(-q --set colloids.count=0 --set box.lx=12 --set box.ly=24 --set box.x_boundary='"periodic"' --set run.steps=200)
mkdir -p p1 p3
(cd p1 && "${mpi[@]}" -np 1 "$clogsim" run "${periodic[@]}" -o run)
(cd p3 && timeout 120 "${mpi[@]}" -np 3 "$clogsim" run "${periodic[@]}" -o run)
same_folder p1/run p3/run

echo "== 1b. the sticky colloid system (replicated colloids, force sums reduced)"
sticky=(-q --set box.lx=20 --set box.ly=48 --set colloids.count=8 --set colloids.wall='"sticky"'
        --set solvent.body_force=0.002 --set run.steps=300 --set output.vtk_interval=100
        --set output.checkpoint_interval=150)
mkdir -p cs && (cd cs && "$clogsim" run "${sticky[@]}" "${exact[@]}" -o run)
cref=$(digest cs/run/checkpoints/checkpoint_000000000300.h5)
deposited=$(grep -v '^#' cs/run/timeseries.csv | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "deposited") c = i }
                                                          END { print $c }')
echo "one process: $cref, $deposited disc(s) deposited at the end"
[ "${deposited:-0}" -ge 1 ] || fail "no disc deposited: the colloid check would not see the sticky wall"
on_ranks c "$cref" "timeseries.csv coverage.csv" "${sticky[@]}"

echo "== 1c. in-run frames: the same images on 1 and 2 ranks"
mkdir -p f1 f2
(cd f1 && "${mpi[@]}" -np 1 "$clogsim" run "${base[@]}" --set output.frame_interval=100 -o run)
(cd f2 && timeout 120 "${mpi[@]}" -np 2 "$clogsim" run "${base[@]}" --set output.frame_interval=100 -o run)
[ "$(ls f2/run/frames_*/*.png | wc -l)" -ge 3 ] || fail "the 2-rank run drew no frames"
same_folder f1/run f2/run

echo "== 1d. run.stop_when_settled: every rank stops at the step one process stops at"
settle=(-q --set box.lx=8 --set box.ly=24 --set colloids.count=2 --set colloids.wall='"sticky"'
        --set solvent.body_force=0.002 --set run.steps=20000 --set output.vtk_interval=0 --set output.interval=100
        --set run.stop_when_settled=true --set run.settle_window=500 --set run.settle_tolerance=0.5)
mkdir -p ss && (cd ss && "$clogsim" run "${settle[@]}" "${exact[@]}" -o run)
sstep=$(sed -n 's/^stopped at step \([0-9]*\) of 20000: settled.*/\1/p' ss/run/summary.txt)
[ -n "$sstep" ] || { cat ss/run/summary.txt >&2; fail "the one-process run did not settle: the check would not see a stop"; }
for n in 2 3; do
  mkdir -p ss$n && (cd ss$n && timeout 120 "${mpi[@]}" -np $n "$clogsim" run "${settle[@]}" -o run)
  grep -q "^stopped at step $sstep of 20000: settled" ss$n/run/summary.txt ||
    { cat ss$n/run/summary.txt >&2; fail "$n ranks did not settle at step $sstep"; }
  [ "$(digest ss$n/run)" = "$(digest ss/run)" ] || fail "$n ranks settled in another state than one process"
done
echo "settled at step $sstep on 1, 2 and 3 ranks, in state $(digest ss/run)"

echo "== bad input: one line, a non-zero exit, nothing written"
for bad in "--set solvent.density=-1" "--set box.ly=6" "--set box.lz=8 --set output.frame_interval=100" \
           "--set run.decomposition=\"2x2\"" "--set run.decomposition=\"5x1\""; do
  rc=0
  timeout 60 "${mpi[@]}" -np 4 "$clogsim" run "${base[@]}" $bad -o refused 2> refused.err || rc=$?
  lines=$(grep -c "clogsim: error" refused.err || true)
  echo "$bad: exit $rc, $(grep "clogsim: error" refused.err | head -1)"
  [ "$rc" != 0 ] && [ "$rc" != 124 ] && [ "$lines" = 1 ] || { cat refused.err >&2; fail "$bad: exit $rc, $lines error lines"; }
  [ ! -e refused ] || fail "$bad: the refused run wrote its folder"
done

echo "== 2. restart on another number of ranks"
mkdir -p half && (cd half && timeout 120 "${mpi[@]}" -np 2 "$clogsim" run "${base[@]}" --set run.steps=150 -o run)
(cd half && timeout 120 "${mpi[@]}" -np 3 "$clogsim" run -q --restart run --set run.steps=300)
d=$(digest half/run/checkpoints/checkpoint_000000000300.h5)
echo "2 ranks to step 150, then 3 ranks to 300: $d"
[ "$d" = "$ref" ] || fail "the continued run ends in $d, the straight run in $ref"
cmp -s np2/run/timeseries.csv half/run/timeseries.csv || fail "the continued run's time series differs"
same_fields np2/run half/run  # the field sums of steps 101-150 were gathered, and scattered over 3 ranks
# Checkpoints are written by the ranks together, not from a gather: one at
# step 75 (no output reads the solvent there: the output intervals are
# multiples of 10) continues exactly too, on 3 ranks, and trims the newer
# checkpoint of step 120.
mkdir -p q && (cd q && timeout 120 "${mpi[@]}" -np 2 "$clogsim" run "${base[@]}" --set run.steps=120 \
  --set output.checkpoint_interval=75 -o run)
(cd q && timeout 120 "${mpi[@]}" -np 3 "$clogsim" run -q --restart run/checkpoints/checkpoint_000000000075.h5 \
  --set run.steps=300 --set output.checkpoint_interval=150)
d=$(digest q/run/checkpoints/checkpoint_000000000300.h5)
echo "2 ranks to step 120, checkpoint at 75, then 3 ranks from 75 to 300: $d"
[ "$d" = "$ref" ] || fail "the run continued from step 75 ends in $d, the straight run in $ref"
cmp -s np2/run/timeseries.csv q/run/timeseries.csv || fail "the run continued from step 75 has another time series"
mkdir -p chalf && (cd chalf && timeout 120 "${mpi[@]}" -np 2 "$clogsim" run "${sticky[@]}" --set run.steps=150 -o run)
(cd chalf && timeout 120 "${mpi[@]}" -np 3 "$clogsim" run -q --restart run --set run.steps=300)
d=$(digest chalf/run/checkpoints/checkpoint_000000000300.h5)
echo "colloids, 2 ranks to step 150, then 3 ranks to 300: $d"
[ "$d" = "$cref" ] || fail "the continued colloid run ends in $d, the straight run in $cref"

echo "== restarts refused: one line from rank 0 (which alone reads the checkpoint), the folder untouched"
cp -r half/run damaged
for f in damaged/checkpoints/*.h5; do printf 'XXXX' | dd of="$f" bs=1 seek=4096 conv=notrunc status=none; done
cp -r damaged damaged.before
for bad in "--restart damaged --set run.steps=600" "--restart half/run --set run.steps=600 --set box.lx=20"; do
  rc=0
  timeout 60 "${mpi[@]}" -np 3 "$clogsim" run -q $bad 2> refused.err || rc=$?
  lines=$(grep -c "clogsim: error" refused.err || true)
  echo "$bad: exit $rc, $(grep "clogsim: error" refused.err | head -1)"
  [ "$rc" != 0 ] && [ "$rc" != 124 ] && [ "$lines" = 1 ] || { cat refused.err >&2; fail "$bad: exit $rc, $lines error lines"; }
done
diff -r damaged damaged.before > /dev/null || fail "a refused restart changed its run folder"

echo "== 3a. SIGTERM to mpirun"
long=(-q --set colloids.count=0 --set box.lx=16 --set box.ly=36 --set solvent.body_force=0.002
      --set run.steps=100000000 --set output.checkpoint_interval=1000000)
sigterm_continues "${long[@]}"

echo "== 3b. SIGKILL of one rank"
sigkill_restarts "${long[@]}"

echo "== 3c. an error on one rank"
error_on_one_rank "${base[@]}"
echo "== 3d. a full disk under the ranks' checkpoint"
# A 1 MB tmpfs (root only; skipped with a note where it cannot be mounted):
# the third checkpoint of a 16 x 36 box (370 kB each) does not fit. The job must end with
# the full-disk message and exit 3, and leave the first checkpoint whole.
if full_disk 1M 2 'h5[^ ]*' yes "${base[@]}" --set output.checkpoint_interval=50 --set output.vtk_interval=0 \
     --set solvent.density=20; then
  # The VTK pieces on a disk that fills up: every rank stops, one line says why.
  full_disk 48k 3 '_p[0-9].vti' no "${base[@]}" --set output.vtk_interval=10 --set output.field_sample_interval=10 \
    --set output.checkpoint_interval=0
else
  echo "full disk: not checked (tmpfs cannot be mounted here)"
fi
echo "decomposition.sh: all checks passed"

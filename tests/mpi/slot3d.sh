#!/usr/bin/env bash
# MPI runs of the 3-D slot's solvent (tests/CMakeLists.txt runs this under CTest):
#   1. the same state, bit for bit, on 1, 2, 3 and 4 ranks (and 2 ranks x 2
#      threads; walls in x and z, mirror fill, thermostat, body force), equal
#      to one process with exact sums and no sort; the run folders of 2-4 ranks
#      hold the bytes of the 1-rank one (summary.txt aside) but for the VTK
#      fields, which 2 or more ranks write in pieces: ParaView reads them as
#      the same grids with the same values as the one process's; a periodic box, a run started on
#      the clean duct flow with the rest fill likewise;
#      the slot with spheres on sticky walls (replicated, forces reduced)
#      likewise, its spheres' series too;
#   1b. ranks along z too (run.decomposition 1x2, 2x2, 1x3; walls, periodic,
#      spheres): the same state and time series, the same fields as
#      ParaView reads them; a slot too short for slabs
#      along y alone is split along z by the auto layout;
#   2. a 2-rank run continued on 3 ranks equals the straight run, with and
#      without spheres; so does a 2 x 2 run continued on 3 ranks along y;
#   3. SIGTERM to mpirun stops every rank with a checkpoint that continues
#      the run exactly; SIGKILL of one rank leaves the last checkpoint whole
#      and the run restartable; an error on one rank ends the job with its message
#      (no hang); a full disk under a checkpoint or a field file ends
#      the job with one full-disk line and exit 3, the last checkpoint whole;
#   4. bad input (spheres that cannot fit, slabs too thin for the mirror
#      rows, a layout for another number of ranks, too few layers per z
#      slab, a malformed layout): one line, a non-zero exit, nothing written.
# Usage: tests/mpi/slot3d.sh CLOGSIM MPIRUN WORKDIR PVPYTHON
set -euo pipefail
[ $# = 4 ] || { echo "usage: $0 CLOGSIM MPIRUN WORKDIR PVPYTHON" >&2; exit 2; }
clogsim=$1 mpirun=$2 work=$3 pvpython=$4
here=$(cd "$(dirname "$0")" && pwd)
compare_runs=$here/../../pipelines/paraview/compare_runs.py
rm -rf "$work" && mkdir -p "$work" && cd "$work"
mpi=("$mpirun" --allow-run-as-root --oversubscribe)
exec < /dev/null  # mpirun forwards its standard input to rank 0: none here
exact=(--set solvent.exact_sums=true --set solvent.sort_interval=0)
# shellcheck source=common.sh
source "$here/common.sh"
base=(-q --set box.lx=8 --set box.ly=24 --set box.lz=6 --set solvent.body_force=0.002 --set run.steps=200
      --set output.vtk_interval=50 --set output.checkpoint_interval=100)
end=checkpoints/checkpoint_000000000200.h5

# on_ranks NAME RANKS ARGS...: runs ARGS on each of RANKS into NAME<n>; every one
# ends in the state of one process with exact sums and no sort (NAMEs), and
# holds the bytes of the first one's folder.
on_ranks() {
  local name=$1 ranks=$2 n first="" ref d
  shift 2
  "$clogsim" run "$@" "${exact[@]}" -o ${name}s
  ref=$(digest ${name}s/$end)
  [ -n "$ref" ] || fail "no digest of the one-process run $name"
  for n in $ranks; do
    timeout 120 "${mpi[@]}" -np "$n" "$clogsim" run "$@" -o $name$n
    d=$(digest $name$n/$end)
    echo "$name, $n ranks: $d (one process, exact sums, no sort: $ref)"
    [ "$d" = "$ref" ] || fail "$name: $n ranks end in state $d, one process in $ref"
    cmp -s ${name}s/timeseries.csv $name$n/timeseries.csv || fail "$name: the time series of $n ranks differs"
    if [ -z "$first" ]; then first=$n; continue; fi
    same_folder $name$first $name$n
  done
}

echo "== 1. decomposition independence"
on_ranks w "1 2 3 4" "${base[@]}"
same_fields ws w2
# One rank writes plain .vti files; more write a piece per rank and a .pvti.
grep -q 'fields_000000000100.vti"' w1/fields.pvd || fail "1 rank: fields.pvd lists no .vti"
grep -q 'fields_000000000100.pvti"' w3/fields.pvd || fail "3 ranks: fields.pvd lists no .pvti"
[ "$(ls w3/fields/fields_000000000100_p*.vti | wc -l)" = 3 ] || fail "3 ranks: not 3 pieces"
[ ! -e w3/fields/fields_000000000100.vti ] || fail "3 ranks also wrote the whole grid's file"
mkdir -p t && timeout 120 "${mpi[@]}" -np 2 -x OMP_NUM_THREADS=2 -x OMP_WAIT_POLICY=passive "$clogsim" run \
  "${base[@]}" --set run.threads=2 -o t/run
[ "$(digest t/run/$end)" = "$(digest w1/$end)" ] || fail "2 ranks x 2 threads end in another state"
echo "2 ranks x 2 threads: $(digest t/run/$end)"
# A floating-sum run is a different state (the comparison can fail).
"$clogsim" run "${base[@]}" -o plain
[ "$(digest plain/$end)" != "$(digest w1/$end)" ] || fail "floating sums gave the exact state"
on_ranks p "1 3" "${base[@]}" --set box.x_boundary='"periodic"' --set box.z_boundary='"periodic"' \
  --set solvent.body_force=0
on_ranks f "2 4" "${base[@]}" --set box.ly=32 --set flow.initial_profile='"poiseuille"' \
  --set solvent.wall_fill='"rest"' --set solvent.thermostat='"none"'

spheres=(-q -c "$here/../../pipelines/slot3d/slot.toml" --set box.ly=40 --set colloids.count=10 --set run.steps=200
         --set output.vtk_interval=50 --set output.checkpoint_interval=100)
on_ranks c "1 2 3" "${spheres[@]}"
same_fields cs c2
awk -F, '$1 == 200 && $9 > 0 { found = 1 } END { exit !found }' c2/timeseries.csv || fail "no sphere deposited in the sphere run"

# on_layouts NAME "LAYOUTS" ARGS...: ARGS on each layout of run.decomposition
# (ranks along y x along z, on that many ranks) into NAME<layout>; each ends
# in the state and the time series of the one-process run NAMEs (on_ranks
# made it). The folders are not compared: their config records the layout.
on_layouts() {
  local name=$1 layouts=$2 l d ref
  shift 2
  ref=$(digest ${name}s/$end)
  for l in $layouts; do
    timeout 120 "${mpi[@]}" -np $(( ${l%x*} * ${l#*x} )) "$clogsim" run "$@" --set "run.decomposition=\"$l\"" \
      -o $name$l
    d=$(digest $name$l/$end)
    echo "$name, layout $l: $d (one process: $ref)"
    [ "$d" = "$ref" ] || fail "$name: layout $l ends in state $d, one process in $ref"
    cmp -s ${name}s/timeseries.csv $name$l/timeseries.csv || fail "$name: the time series of layout $l differs"
  done
}

echo "== 1b. ranks along z too (run.decomposition)"
on_layouts w "1x2 2x2 1x3" "${base[@]}"
on_layouts p "1x2 2x2" "${base[@]}" --set box.x_boundary='"periodic"' --set box.z_boundary='"periodic"' \
  --set solvent.body_force=0
on_layouts c "2x2 1x2" "${spheres[@]}"
# The field pieces' margins folded along z (past the walls, or round the
# periodic z) and into the diagonal neighbour of a 2 x 2 layout.
same_fields ws w2x2
same_fields ws w1x3
same_fields ps p1x2
same_fields ps p2x2
# A slot too short for slabs along y alone: auto splits it along z.
short=("${base[@]:1}" --set box.ly=12)  # without -q: the MPI line names the layout
"$clogsim" run "${short[@]}" "${exact[@]}" -o shorts > /dev/null
timeout 120 "${mpi[@]}" -np 2 "$clogsim" run "${short[@]}" -o short2 > short2.out
grep -q "MPI: 2 ranks (1 along y x 2 along z)" short2.out || { cat short2.out >&2; fail "auto did not split the short slot along z"; }
[ "$(digest short2/$end)" = "$(digest shorts/$end)" ] || fail "the short slot on 1x2 ends in another state"
echo "short slot (box.ly = 12), 2 ranks: auto layout 1x2, $(digest short2/$end)"

echo "== 2. restart on another number of ranks"
# continued NAME REF ARGS...: ARGS on 2 ranks to step 130, continued on 3 ranks
# to 200, ends in the state of the straight run REF.
continued() {
  local name=$1 ref=$2 d
  shift 2
  timeout 120 "${mpi[@]}" -np 2 "$clogsim" run "$@" --set run.steps=130 -o $name
  timeout 120 "${mpi[@]}" -np 3 "$clogsim" run -q --restart $name --set run.steps=200
  d=$(digest $name/$end)
  echo "$name: 2 ranks to step 130, then 3 ranks to 200: $d"
  [ "$d" = "$(digest $ref/$end)" ] || fail "$name ends in $d, the straight run in $(digest $ref/$end)"
}
continued half w1 "${base[@]}"
# The last field file's sums crossed the restart: its .pvti and pieces hold
# the bytes of the straight run on 3 ranks.
for f in fields_000000000200.pvti fields_000000000200_p{0,1,2}.vti; do
  cmp -s w3/fields/$f half/fields/$f || fail "the continued run's $f differs from the straight run's"
done
same_fields w1 half
continued chalf c1 "${spheres[@]}"
# From 2 x 2 ranks to 3 along y.
timeout 120 "${mpi[@]}" -np 4 "$clogsim" run "${spheres[@]}" --set run.decomposition='"2x2"' --set run.steps=130 -o lhalf
timeout 120 "${mpi[@]}" -np 3 "$clogsim" run -q --restart lhalf --set run.decomposition='"auto"' --set run.steps=200
[ "$(digest lhalf/$end)" = "$(digest c1/$end)" ] || fail "the run continued from layout 2x2 on 3 ranks ends elsewhere"
echo "lhalf: layout 2x2 to step 130, then 3 ranks to 200: $(digest lhalf/$end)"

echo "== 3. SIGTERM to mpirun"
long=(-q --set box.lx=8 --set box.ly=24 --set box.lz=6 --set solvent.body_force=0.002 --set run.steps=100000000
      --set output.checkpoint_interval=1000000)
sigterm_continues "${long[@]}"

echo "== 3a. SIGKILL of one rank"
sigkill_restarts "${long[@]}"

echo "== 3b. an error on one rank"
error_on_one_rank "${base[@]}"

echo "== 3c. a full disk under the ranks' checkpoint, and under a rank's field piece"
# A 1 MB tmpfs (root only; skipped with a note where it cannot be mounted):
# the second checkpoint (550 kB each at M = 10) does not fit. The job ends
# with the full-disk message and exit 3, and the first checkpoint stays whole.
if full_disk 1M 2 'h5[^ ]*' yes "${base[@]}" --set solvent.density=10 --set output.vtk_interval=0 \
     --set output.checkpoint_interval=50; then
  full_disk 64k 2 '_p[0-9].vti' no "${base[@]}" --set output.vtk_interval=10 --set output.field_sample_interval=10 \
    --set output.checkpoint_interval=0
else
  echo "full disk: not checked (tmpfs cannot be mounted here)"
fi

echo "== 4. bad input: one line, a non-zero exit, nothing written"
for bad in "--set colloids.count=3000" "--set run.decomposition=\"2x1\" --set box.ly=12" \
           "--set run.decomposition=\"3x1\"" "--set run.decomposition=\"1x2\" --set box.z_boundary=\"periodic\" --set box.lz=3" \
           "--set run.decomposition=\"2by1\""; do
  rc=0
  timeout 60 "${mpi[@]}" -np 2 "$clogsim" run "${base[@]}" $bad -o refused 2> refused.err || rc=$?
  lines=$(grep -c "clogsim: error" refused.err || true)
  echo "$bad: exit $rc, $(grep "clogsim: error" refused.err | head -1)"
  [ "$rc" = 2 ] && [ "$lines" = 1 ] || { cat refused.err >&2; fail "$bad: exit $rc, $lines error lines"; }
  [ ! -e refused ] || fail "$bad: the refused run wrote its folder"
done
echo "slot3d MPI: all checks passed"

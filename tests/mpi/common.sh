# Shared by the MPI test scripts (sourced, after they set clogsim, mpi: the
# mpirun command with its flags, exact: the one-process flags that
# reproduce an MPI run bit for bit, pvpython and compare_runs).
fail() { echo "FAIL: $*" >&2; exit 1; }
digest() { "$clogsim" inspect "$1" | sed -n 's/^state digest: //p'; }
same_fields() {  # the VTK series of two run folders, as ParaView reads them (needs pvpython, compare_runs)
  "$pvpython" "$compare_runs" "$1" "$2" > compare.out 2>&1 || { cat compare.out >&2; fail "ParaView reads other data in $2 than in $1"; }
  echo "$1 and $2: $(tail -1 compare.out)"
}
same_folder() {  # every file of two run folders, summary.txt (timings) aside; the fields as ParaView reads them
  local skip=(-x summary.txt -x fields -x fields.pvd)
  diff -rq "${skip[@]}" "$1" "$2" >/dev/null || { diff -rq "${skip[@]}" "$1" "$2" >&2; fail "$1 and $2 differ"; }
  [ ! -e "$1/fields.pvd" ] || same_fields "$1" "$2"
}

# sigterm_continues ARGS...: `clogsim run ARGS` (a long run.steps) on 2 ranks,
# stopped by SIGTERM to mpirun, prints the stop message, exits non-zero and
# leaves a checkpoint; continued on 3 ranks for 40 steps it ends in the state
# of one process run straight to that step (folders term and straight).
sigterm_continues() {
  "${mpi[@]}" -np 2 "$clogsim" run "$@" -o term 2> term.err &
  local pid=$! rc=0 ckpt step to
  sleep 2
  kill -TERM $pid
  wait $pid || rc=$?
  grep -q "stopped by signal 15" term.err || { cat term.err >&2; fail "no stop message after SIGTERM"; }
  [ "$rc" != 0 ] || fail "mpirun exited 0 after SIGTERM"
  ckpt=$(ls term/checkpoints/checkpoint_*.h5 | tail -1)
  step=$((10#$(basename "$ckpt" .h5 | sed 's/checkpoint_//')))
  echo "stopped at step $step (mpirun exit $rc)"
  [ "$step" -gt 0 ] || fail "no checkpoint after SIGTERM"
  to=$((step + 40))
  timeout 120 "${mpi[@]}" -np 3 "$clogsim" run -q --restart term --set run.steps=$to
  "$clogsim" run "$@" --set run.steps=$to "${exact[@]}" --set output.checkpoint_interval=0 -o straight
  [ "$(digest term)" = "$(digest straight)" ] || fail "the run stopped by SIGTERM and continued differs from a straight one"
}

# sigkill_restarts ARGS...: `clogsim run ARGS` (a long run.steps) on 2 ranks with
# frequent checkpoints; one rank killed (SIGKILL) after the first: mpirun ends
# non-zero, the newest checkpoint passes inspect, and the run continued from
# it for 30 steps ends in the state of one process run straight to that step
# (folders killed and straight2).
sigkill_restarts() {
  "${mpi[@]}" -np 2 "$clogsim" run "$@" --set output.checkpoint_interval=200 -o killed 2> killed.err &
  local pid=$! rc=0 victim last
  for _ in $(seq 1 100); do compgen -G "killed/checkpoints/checkpoint_*.h5" >/dev/null && break; sleep 0.1; done
  sleep 0.3  # a few more checkpoints: one may be being written when the rank dies
  victim=$(pgrep -f "clogsim run .* -o killed" | tail -1)
  [ -n "$victim" ] || fail "no rank to kill"
  kill -KILL "$victim"
  timeout 60 tail --pid=$pid -f /dev/null || fail "mpirun still runs 60 s after a rank was killed"
  wait $pid || rc=$?
  [ "$rc" != 0 ] || fail "mpirun exited 0 after a rank was killed"
  "$clogsim" inspect killed > killed.inspect || { cat killed.inspect >&2; fail "the last checkpoint does not pass inspect"; }
  last=$((10#$(sed -n 's/^step: //p' killed.inspect)))
  echo "rank $victim killed; newest whole checkpoint at step $last"
  timeout 120 "${mpi[@]}" -np 2 "$clogsim" run -q --restart killed --set run.steps=$((last + 30))
  "$clogsim" run "$@" --set run.steps=$((last + 30)) "${exact[@]}" --set output.checkpoint_interval=0 -o straight2
  [ "$(digest killed)" = "$(digest straight2)" ] || fail "the run continued after SIGKILL differs from a straight one"
}

# error_on_one_rank ARGS...: `clogsim run ARGS` on 3 ranks with rank 1 made to
# throw at step 40 (CLOGSIM_FAIL_AT) ends the job with that rank's message,
# not a hang.
error_on_one_rank() {
  local rc=0
  CLOGSIM_FAIL_AT=1:40 timeout 60 "${mpi[@]}" -x CLOGSIM_FAIL_AT -np 3 "$clogsim" run "$@" -o failing \
    2> failing.err || rc=$?
  [ "$rc" != 0 ] && [ "$rc" != 124 ] || { cat failing.err >&2; fail "exit $rc (124: a hang) after an error on rank 1"; }
  grep -q "clogsim: error (rank 1 of 3): failure injected by CLOGSIM_FAIL_AT=1:40 at step 40" failing.err ||
    { cat failing.err >&2; fail "the error's message is missing"; }
  echo "rank 1 failed at step 40: job ended with exit $rc and the message"
}

# full_disk SIZE NP WHERE CHECKPOINT ARGS...: `clogsim run ARGS` on NP ranks into
# full/run, a tmpfs of SIZE, ends with exit 3 and one full-disk error line
# whose file name ends in WHERE (a regular expression); with CHECKPOINT = yes
# the newest checkpoint left there passes inspect. Returns 1, checking
# nothing, where a tmpfs cannot be mounted (not root).
full_disk() {
  local size=$1 np=$2 where=$3 checkpoint=$4 rc=0
  shift 4
  mkdir -p full
  mount -t tmpfs -o size="$size" tmpfs full 2>/dev/null || return 1
  timeout 60 "${mpi[@]}" -np "$np" "$clogsim" run "$@" -o full/run 2> full.err || rc=$?
  grep -q "$where': No space left on device (the disk is full" full.err && [ "$rc" = 3 ] &&
    [ "$(grep -c 'clogsim: error' full.err)" = 1 ] ||
    { cat full.err >&2; umount full; fail "a full disk: exit $rc, not one full-disk line naming $where"; }
  echo "full disk ($size): exit 3, $(grep 'clogsim: error' full.err | cut -c1-100)..."
  if [ "$checkpoint" = yes ]; then
    "$clogsim" inspect full/run > full.inspect ||
      { cat full.inspect >&2; umount full; fail "the checkpoint before the full disk is damaged"; }
    echo "the checkpoint of step $(sed -n 's/^step: //p' full.inspect) is whole"
  fi
  umount full
}

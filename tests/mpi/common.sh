# Shared by the MPI test scripts (sourced, after they set clogsim, mpi: the
# mpirun command with its flags, and exact: the one-process flags that
# reproduce an MPI run bit for bit).
fail() { echo "FAIL: $*" >&2; exit 1; }
digest() { "$clogsim" inspect "$1" | sed -n 's/^state digest: //p'; }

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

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

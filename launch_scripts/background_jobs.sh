# Sourced by the launch scripts that start roscore/roslaunch in the background: append each job's pid
# to `pids`; on exit they are stopped. Background jobs of a non-interactive shell ignore SIGINT, so
# they get SIGTERM (roslaunch shuts its nodes down on it) and SIGKILL if still there after 10 s.
pids=()
stop_background_jobs() {
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for _ in $(seq 1 50); do
    alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [ "$alive" = 0 ] && return
    sleep 0.2
  done
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
}
trap stop_background_jobs EXIT

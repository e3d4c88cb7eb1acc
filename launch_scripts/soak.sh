#!/usr/bin/env bash
# Soak: many consecutive /retrieve_object goals against one running system; ends with a one-line summary.
set -uo pipefail

usage() {
  cat <<'EOF'
Usage: launch_scripts/soak.sh [--goals N] [--seed S] [--cancel-fraction F] [--time-limit S] [--port P]
         [--host ADDRESS] [--no-install] [--help]

Runs setup.sh, starts its own roscore (port P, default 11350: never a user's running system) and
retrieval_bringup/retrieve.launch once, then sends N (default 100) /retrieve_object goals in a row
(test/soak.py), each on a new generated scene loaded through the driver's ~generate_scene (seeds
S, S+1, ..., small and large alternately), with execution; a seeded fraction F (default 0.1) of
them is cancelled 1-10 s after it starts. Per goal: the terminal state, its time and every node's
resident memory (catkin_ws/build/soak/soak.csv); the last line is the summary:
  SOAK goals=N terminal=N ABORTED=.. PREEMPTED=.. SUCCEEDED=.. cancels=.. success_uncancelled=a/b
       node_deaths=0 rss_growth_max=+x% (node, goal 10 -> N) max_goal_s=..
       [rss_window_growth_max=+y% (node, median of goals 10-19 -> N-9..N): from 29 goals on]
Exits 1 when a goal did not end within its time limit plus 240 s or a node died.

  --goals N            goals (default 100)
  --seed S             first scene seed (default 1)
  --cancel-fraction F  share of goals cancelled while running (default 0.1)
  --time-limit S       each goal's time_limit in s (default 120)
  --port P             the roscore's port (default 11350)
  --host ADDRESS       reachable from the network at ADDRESS (default: loopback only; README "Network")
  --no-install         skip the Debian package check
EOF
}

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
setup_args=()
soak_args=()
port=11350
host=""
while [ $# -gt 0 ]; do
  case "$1" in
    --goals|--seed|--cancel-fraction|--time-limit)
      [[ "${2:-}" =~ ^[0-9]+([.][0-9]+)?$ ]] || { echo "soak.sh: $1 needs a non-negative number" >&2; exit 2; }
      soak_args+=("$1" "$2"); shift ;;
    --port) [[ "${2:-}" =~ ^[0-9]+$ ]] || { echo "soak.sh: --port needs a number" >&2; exit 2; }
            port="$2"; shift ;;
    --host) host="${2:?--host needs an address of this machine}"; shift ;;
    --no-install) setup_args+=(--no-install) ;;
    -h|--help) usage; exit 0 ;;
    *) echo "soak.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

"$root/launch_scripts/setup.sh" "${setup_args[@]}" || exit 1
export PATH="/usr/bin:$PATH"
export ROS_MASTER_URI="http://localhost:$port"
set +u  # ROS's setup files read unset variables
# shellcheck disable=SC1091
source "$root/catkin_ws/devel/setup.bash"
set -u
# shellcheck source=ros_network.sh
source "$root/launch_scripts/ros_network.sh"
ros_network_setup soak.sh "$host" || exit 2

out="$root/catkin_ws/build/soak"
mkdir -p "$out"
# shellcheck source=background_jobs.sh
source "$root/launch_scripts/background_jobs.sh"

if rosnode list > /dev/null 2>&1; then
  echo "soak.sh: a ROS master already runs on port $port; pick another with --port" >&2
  exit 2
fi
roscore -p "$port" > "$out/roscore.log" 2>&1 &
pids+=($!)
for _ in $(seq 1 50); do rosnode list > /dev/null 2>&1 && break; sleep 0.2; done
rosnode list > /dev/null 2>&1 || { echo "soak.sh: roscore did not come up (see $out/roscore.log)" >&2; exit 1; }
echo "soak.sh: bringing up retrieve.launch (log: $out/bringup.log)"
roslaunch --wait retrieval_bringup retrieve.launch time_scale:=4.0 > "$out/bringup.log" 2>&1 &
pids+=($!)
/usr/bin/python3 "$root/test/soak.py" "${soak_args[@]}" --csv "$out/soak.csv" 2>&1 | tee "$out/soak.log"
exit "${PIPESTATUS[0]}"

#!/usr/bin/env bash
# The main job: bring up the simulated UR5e in front of a cluttered cabinet and report what it sees.
set -euo pipefail

usage() {
  cat <<'EOF'
Usage: launch_scripts/retrieve.sh [--scene FILE | --seed N [--size small|large]] [--rviz] [--no-install] [--help]

Runs setup.sh (install when missing + Release build), then uses the roscore at $ROS_MASTER_URI
(default http://localhost:11311) or starts one on loopback, brings up the simulator (driver,
robot_state_publisher) on the default scene, and prints what the robot knows and sees: the
cabinet box, the detector's class list and one wrist-camera capture summarised per object.
Everything it started is stopped on exit; a roscore that was already running is left alone.

  --scene FILE     a scene file (YAML; README "Scene files"); default: the shipped default scene
  --seed N         generate a seeded scene instead (paper §IV distribution)
  --size S         small (default) or large, with --seed
  --rviz           also open RViz with rviz/retrieval.rviz (needs a display; see README)
  --no-install     skip the Debian package check
EOF
}

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
setup_args=()
launch_args=()
rviz=0
while [ $# -gt 0 ]; do
  case "$1" in
    --scene) f="${2:?--scene needs a file}"; [ -f "$f" ] || { echo "retrieve.sh: no such scene file: $f" >&2; exit 2; }
             launch_args+=("scene_file:=$(cd "$(dirname "$f")" && pwd)/$(basename "$f")"); shift ;;
    --seed) [[ "${2:-}" =~ ^[0-9]+$ ]] || { echo "retrieve.sh: --seed needs a non-negative integer" >&2; exit 2; }
            launch_args+=("seed:=$2"); shift ;;
    --size) [[ "${2:-}" =~ ^(small|large)$ ]] || { echo "retrieve.sh: --size must be small or large" >&2; exit 2; }
            launch_args+=("size:=$2"); shift ;;
    --rviz) rviz=1 ;;
    --no-install) setup_args+=(--no-install) ;;
    -h|--help) usage; exit 0 ;;
    *) echo "retrieve.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

"$root/launch_scripts/setup.sh" "${setup_args[@]}"

export PATH="/usr/bin:$PATH"
export ROS_HOSTNAME="${ROS_HOSTNAME:-localhost}"
export ROS_MASTER_URI="${ROS_MASTER_URI:-http://localhost:11311}"
set +u  # ROS's setup files read unset variables
# shellcheck disable=SC1091
source "$root/catkin_ws/devel/setup.bash"
set -u

logs="$(mktemp -d /tmp/retrieve.XXXXXX)"
pids=()
# Background jobs of a non-interactive shell ignore SIGINT, so stop them with SIGTERM (roslaunch
# shuts its nodes down on it) and kill whatever is still there after 10 s.
cleanup() {
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for _ in $(seq 1 50); do
    alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [ "$alive" = 0 ] && return
    sleep 0.2
  done
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT

if rosnode list >/dev/null 2>&1; then
  echo "retrieve.sh: using the running ROS master at $ROS_MASTER_URI"
else
  port="${ROS_MASTER_URI##*:}"
  port="${port%%/*}"
  echo "retrieve.sh: starting roscore on localhost:$port (log: $logs/roscore.log)"
  roscore -p "$port" > "$logs/roscore.log" 2>&1 &
  pids+=($!)
  for _ in $(seq 1 50); do rosnode list >/dev/null 2>&1 && break; sleep 0.2; done
  rosnode list >/dev/null 2>&1 || { echo "retrieve.sh: roscore did not come up (see $logs/roscore.log)" >&2; exit 1; }
fi

echo "retrieve.sh: bringing up the simulator (log: $logs/bringup.log)"
roslaunch --wait retrieval_bringup retrieve.launch "${launch_args[@]}" > "$logs/bringup.log" 2>&1 &
pids+=($!)
if [ "$rviz" = 1 ]; then
  rviz -d "$root/rviz/retrieval.rviz" > "$logs/rviz.log" 2>&1 &
  pids+=($!)
fi

if ! rosrun retrieval_bringup describe_scene.py; then
  echo "retrieve.sh: failed; the last lines of the bring-up log:" >&2
  tail -n 30 "$logs/bringup.log" >&2
  exit 1
fi
echo "retrieve.sh: done (logs in $logs)"

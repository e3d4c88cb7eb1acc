#!/usr/bin/env bash
# The main job: bring up the simulated UR5e in front of a cluttered cabinet, report what it sees, and
# retrieve the target through the /retrieve_object action (sense, plan, execute).
set -euo pipefail

usage() {
  cat <<'EOF'
Usage: launch_scripts/retrieve.sh [--scene FILE | --seed N [--size small|large]] [--target NAME]
         [--variant V] [--planner P] [--no-execute] [--time-scale X] [--strip-dir DIR | --no-strip] [--rviz]
         [--host ADDRESS] [--no-install] [--help]

Runs setup.sh (install when missing + Release build), then uses the roscore at $ROS_MASTER_URI
(default http://localhost:11311) or starts one, brings up the simulator, map fusion,
viewpoint selection and the retrieval server (retrieval_bringup/retrieve.launch) on the default
scene, prints what the robot knows and sees (the cabinet box, the detector's class list, one
wrist-camera capture summarised per object, what fusion made of it), then sends one
/retrieve_object goal and prints its feedback, the paper's metrics, the plan and how its execution
went. The off-screen renderer (retrieval_viz) writes the goal's stage strip (initial scene, after IAS,
SAS and each FAS, each relocation, the target retrieved) and its montage as PNGs; the script prints
their folder. Exits 0 when the target was retrieved. Everything it started is stopped on exit; a
roscore that was already running is left alone.

  --scene FILE     a scene file (YAML; README "Scene files"); default: the shipped default scene
  --seed N         generate a seeded scene instead (paper §IV distribution)
  --size S         small (default) or large, with --seed
  --target NAME    the object to retrieve: a name or class from the detector's list (default: apple,
                   the default scene's target; required with --scene or --seed)
  --variant V      sensing: mas (default), ias_fas, ias_sas, dias, ias
  --planner P      or_mcts (default), ss_mcts, tsad, wtl
  --no-execute     plan only; the arm does not carry the plan out
  --time-scale X   simulated motion runs X times faster than real time (default 2)
  --strip-dir DIR  where the stage strip goes (default: out/strips/<date>-<time> in the repository)
  --no-strip       no renderer, no pictures
  --rviz           also open RViz with rviz/retrieval.rviz (needs a display; see README)
  --host ADDRESS   make the master and the nodes reachable from the network at ADDRESS (this
                   machine's address); default: loopback only (ROS 1 has no authentication, see
                   README "Network")
  --no-install     skip the Debian package check
EOF
}

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
setup_args=()
launch_args=()
client_args=(--reset-map)
execute=1
target=""
time_scale=2
rviz=0
strip_dir="$root/out/strips/$(date +%Y%m%d-%H%M%S)"
strip=1
host=""
while [ $# -gt 0 ]; do
  case "$1" in
    --scene) f="${2:?--scene needs a file}"; [ -f "$f" ] || { echo "retrieve.sh: no such scene file: $f" >&2; exit 2; }
             launch_args+=("scene_file:=$(cd "$(dirname "$f")" && pwd)/$(basename "$f")"); shift ;;
    --seed) [[ "${2:-}" =~ ^[0-9]+$ ]] || { echo "retrieve.sh: --seed needs a non-negative integer" >&2; exit 2; }
            launch_args+=("seed:=$2"); shift ;;
    --size) [[ "${2:-}" =~ ^(small|large)$ ]] || { echo "retrieve.sh: --size must be small or large" >&2; exit 2; }
            launch_args+=("size:=$2"); shift ;;
    --target) target="${2:?--target needs an object name or class}"; shift ;;
    --variant) client_args+=(--variant "${2:?--variant needs a name}"); shift ;;
    --planner) client_args+=(--planner "${2:?--planner needs a name}"); shift ;;
    --no-execute) execute=0 ;;
    --time-scale) [[ "${2:-}" =~ ^[0-9]+([.][0-9]+)?$ ]] || { echo "retrieve.sh: --time-scale needs a positive number" >&2; exit 2; }
                  time_scale="$2"; shift ;;
    --strip-dir) strip_dir="${2:?--strip-dir needs a folder}"; shift ;;
    --no-strip) strip=0 ;;
    --rviz) rviz=1 ;;
    --host) host="${2:?--host needs an address of this machine}"; shift ;;
    --no-install) setup_args+=(--no-install) ;;
    -h|--help) usage; exit 0 ;;
    *) echo "retrieve.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

if [ -z "$target" ]; then
  [ ${#launch_args[@]} = 0 ] || { echo "retrieve.sh: --scene and --seed need --target NAME (the object to retrieve)" >&2; exit 2; }
  target=apple
fi
launch_args+=("time_scale:=$time_scale")
if [ "$strip" = 1 ]; then
  mkdir -p "$strip_dir" || { echo "retrieve.sh: cannot make the strip folder $strip_dir" >&2; exit 2; }
  strip_dir="$(cd "$strip_dir" && pwd)"
  launch_args+=(viz:=true "viz_output_dir:=$strip_dir")
fi

"$root/launch_scripts/setup.sh" "${setup_args[@]}"

export PATH="/usr/bin:$PATH"
export ROS_MASTER_URI="${ROS_MASTER_URI:-http://localhost:11311}"
set +u  # ROS's setup files read unset variables
# shellcheck disable=SC1091
source "$root/catkin_ws/devel/setup.bash"
set -u
# shellcheck source=ros_network.sh
source "$root/launch_scripts/ros_network.sh"
ros_network_setup retrieve.sh "$host" || exit 2

logs="$(mktemp -d /tmp/retrieve.XXXXXX)"
# shellcheck source=background_jobs.sh
source "$root/launch_scripts/background_jobs.sh"

if rosnode list >/dev/null 2>&1; then
  echo "retrieve.sh: using the running ROS master at $ROS_MASTER_URI"
else
  port="${ROS_MASTER_URI##*:}"
  port="${port%%/*}"
  echo "retrieve.sh: starting roscore on $ROS_HOSTNAME:$port (log: $logs/roscore.log)"
  roscore -p "$port" > "$logs/roscore.log" 2>&1 &
  pids+=($!)
  for _ in $(seq 1 50); do rosnode list >/dev/null 2>&1 && break; sleep 0.2; done
  rosnode list >/dev/null 2>&1 || { echo "retrieve.sh: roscore did not come up (see $logs/roscore.log)" >&2; exit 1; }
fi

echo "retrieve.sh: bringing up the simulator, fusion, viewpoint selection and the retrieval server (log: $logs/bringup.log)"
roslaunch --wait retrieval_bringup retrieve.launch "${launch_args[@]}" > "$logs/bringup.log" 2>&1 &
pids+=($!)
if [ "$rviz" = 1 ]; then
  rviz -d "$root/rviz/retrieval.rviz" > "$logs/rviz.log" 2>&1 &
  pids+=($!)
fi

fail() {
  echo "retrieve.sh: $1; the last lines of the bring-up log:" >&2
  tail -n 30 "$logs/bringup.log" >&2
  exit 1
}
rosrun retrieval_bringup describe_scene.py || fail "describing the scene failed"
echo "retrieve.sh: retrieving '$target'"
if [ "$execute" = 1 ]; then client_args+=(--execute); fi
retrieved=0
rosrun retrieval_bringup retrieve_client.py "$target" "${client_args[@]}" && retrieved=1
if [ "$strip" = 1 ]; then
  # The renderer takes the goal's last picture a moment after the result and rewrites the montage
  # after each picture: wait until no new picture has come for two seconds.
  last=-1
  for _ in $(seq 1 30); do
    now=$(find "$strip_dir" -name '[0-9]*_*.png' 2>/dev/null | wc -l)
    [ "$now" = "$last" ] && break
    last=$now
    sleep 2
  done
  montage="$(find "$strip_dir" -name montage.png | sort | tail -n 1)"
  if [ -n "$montage" ]; then
    echo "retrieve.sh: stage strip ($last pictures) in $(dirname "$montage"), montage $montage"
  else
    echo "retrieve.sh: no stage strip was written (see $logs/bringup.log)" >&2
  fi
fi
[ "$retrieved" = 1 ] || fail "the retrieval of '$target' did not succeed"
echo "retrieve.sh: done (logs in $logs)"

#!/usr/bin/env bash
# Install the Debian packages the workspace needs (only when missing) and build it (Release).
# Idempotent: a second run installs nothing and rebuilds only what changed.
set -euo pipefail

usage() {
  cat <<'EOF'
Usage: launch_scripts/setup.sh [--no-install] [--no-build] [--jobs N] [--help]

Installs the Debian packages of the workspace when any is missing (apt-get update once, then
apt-get install), then builds catkin_ws/ in Release with the system Python (/usr/bin), which
catkin, pluginlib and rostest need (a pyenv python3 on PATH lacks the Debian ROS modules).

  --no-install   skip the package check
  --no-build     skip the build
  --jobs N       parallel build jobs (default: number of cores)
After it: source catkin_ws/devel/setup.bash
EOF
}

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
install=1
build=1
jobs="$(nproc)"
while [ $# -gt 0 ]; do
  case "$1" in
    --no-install) install=0 ;;
    --no-build) build=0 ;;
    --jobs) jobs="${2:?--jobs needs a number}"; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "setup.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

# One list, used by this script only: keep it the whole truth of what the workspace needs.
packages=(
  build-essential cmake git clang-14 libclang-rt-14-dev
  ros-core-dev catkin python3-rostest librostest-dev libactionlib-dev python3-actionlib
  libnodelet-dev libnodeletlib-dev libnodeletlib-tools libtf2-ros-dev libtf2-eigen-dev libtf2-sensor-msgs-dev
  librobot-state-publisher-dev ros-robot-state-publisher liburdf-dev libkdl-parser-dev
  libsensor-msgs-dev libgeometry-msgs-dev libtrajectory-msgs-dev libvisualization-msgs-dev
  libstd-srvs-dev python3-std-srvs rosbash python3-rosnode python3-rostopic python3-rosservice
  python3-std-msgs python3-geometry-msgs python3-sensor-msgs python3-trajectory-msgs python3-actionlib-msgs
  python3-visualization-msgs
  liboctomap-dev libpcl-dev libpcl-conversions-dev libompl-dev libfcl-dev libbullet-dev
  liburdfdom-dev libeigen3-dev libyaml-cpp-dev libgtest-dev libgmock-dev
  libosmesa6-dev libpng-dev libfreetype-dev fonts-dejavu-core librviz-dev rviz python3-matplotlib python3-pil python3-numpy
  xvfb x11-apps imagemagick
)

if [ "$install" = 1 ]; then
  missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "setup.sh: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
    sudo_cmd=()
    [ "$(id -u)" = 0 ] || sudo_cmd=(sudo)
    "${sudo_cmd[@]}" apt-get update -q
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
  else
    echo "setup.sh: all ${#packages[@]} Debian packages present"
  fi
fi

if [ "$build" = 1 ]; then
  # The system python first: catkin's and pluginlib's CMake find `python3` on PATH.
  export PATH="/usr/bin:$PATH"
  cd "$root/catkin_ws"
  [ -L src ] || ln -sfn ../src src
  echo "setup.sh: building catkin_ws (Release, $jobs jobs)"
  set +e
  catkin_make -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=ON \
    -j"$jobs" 2>&1 | grep --line-buffered -vE '^\[ *[0-9]+%\] (Built target|Linking)'
  status="${PIPESTATUS[0]}"
  set -e
  [ "$status" = 0 ] || { echo "setup.sh: build failed (catkin_make exit $status)" >&2; exit 1; }
  echo "setup.sh: built; now: source $root/catkin_ws/devel/setup.bash"
fi

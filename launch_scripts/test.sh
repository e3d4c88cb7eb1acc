#!/usr/bin/env bash
# Build the workspace and run every gtest and rostest; end with "N passed, N failed".
set -uo pipefail

usage() {
  cat <<'EOF'
Usage: launch_scripts/test.sh [--no-install] [--package NAME] [--help]

Runs setup.sh (install when missing + Release build), then `catkin_make run_tests` (all gtests and
rostests of the packages), then the system rostests of test/ (the whole robot side brought up
together), then each libFuzzer target for 10 s (launch_scripts/fuzz.sh), then the layering check
(launch_scripts/check_layering.py), then counts the JUnit results of every test. Tests start their own
ROS master on localhost:11322 (never a user's roscore on 11311). Exits non-zero on any failure or error.

  --no-install    skip the Debian package check
  --package NAME  run only the tests of one package (run_tests_NAME; retrieval_system_tests: test/)
EOF
}

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
setup_args=()
target=run_tests
while [ $# -gt 0 ]; do
  case "$1" in
    --no-install) setup_args+=(--no-install) ;;
    --package) target="run_tests_${2:?--package needs a name}"; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "test.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

"$root/launch_scripts/setup.sh" "${setup_args[@]}" || { echo "0 passed, 1 failed"; exit 1; }

export PATH="/usr/bin:$PATH"
export ROS_MASTER_URI=http://localhost:11322
cd "$root/catkin_ws"
set +u  # ROS's setup files read unset variables
# shellcheck disable=SC1091
source devel/setup.bash
set -u
# Master and nodes on loopback only, as retrieve.sh runs them (test/loopback.test checks it).
# shellcheck source=ros_network.sh
source "$root/launch_scripts/ros_network.sh"
ros_network_setup test.sh || exit 2
results="$root/catkin_ws/build/test_results"
rm -rf "$results"

log="$root/catkin_ws/build/run_tests.log"
# Build the test binaries in parallel, then run them one at a time (rostests share a master port).
: > "$log"
make_status=0
if [ "$target" != run_tests_retrieval_system_tests ]; then
  { catkin_make tests -j"$(nproc)" && catkin_make "$target" -j1; } >> "$log" 2>&1
  make_status=$?
fi
# test/ is a package by its package.xml only (nothing to build): rospack finds it on the path.
if [ "$target" = run_tests ] || [ "$target" = run_tests_retrieval_system_tests ]; then
  for launch in "$root"/test/*.test; do
    ROS_PACKAGE_PATH="$root/test:$ROS_PACKAGE_PATH" rostest --results-base-dir "$results" \
      retrieval_system_tests "$(basename "$launch")" >> "$log" 2>&1 || make_status=$?
  done
fi
# Each fuzz target for a few seconds (clang build in catkin_ws/build_fuzz; its replay gtests ran above).
if [ "$target" = run_tests ] || [ "$target" = run_tests_retrieval_fuzz ]; then
  "$root/launch_scripts/fuzz.sh" --time 10 --junit "$results/fuzz/fuzz.xml" >> "$log" 2>&1 || make_status=$?
fi
# The layering rule of DESIGN.md §3 on the sources (one JUnit case per rule).
/usr/bin/python3 "$root/launch_scripts/check_layering.py" "$root" --junit "$results/layering/layering.xml" \
  | tee -a "$log" || make_status=1
grep -E '^\[ *(RUN|  OK|  FAILED|  PASSED) *\]|\[ROSTEST\]|FAILURE|ERROR:|\]\[(passed|FAILURE|ERROR)\]|^fuzz ' "$log" | tail -n 200

/usr/bin/python3 "$root/launch_scripts/count_test_results.py" "$results"
count_status=$?
if [ "$make_status" != 0 ] && [ "$count_status" = 0 ]; then
  echo "test.sh: $target failed (see catkin_ws/build/run_tests.log)" >&2
  tail -n 40 "$log" >&2
  passed=$(/usr/bin/python3 "$root/launch_scripts/count_test_results.py" "$results" --passed-only)
  echo "${passed} passed, 1 failed"
  exit 1
fi
exit "$count_status"

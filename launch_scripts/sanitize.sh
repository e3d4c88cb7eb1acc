#!/usr/bin/env bash
# Build the workspace's gtests with clang 14, AddressSanitizer and UndefinedBehaviorSanitizer, and run them.
set -uo pipefail

usage() {
  cat <<'EOF2'
Usage: launch_scripts/sanitize.sh [--package NAME] [--test NAME]... [--jobs N] [--parallel N] [--time-scale S] [--timeout S] [--no-build] [--help]

Builds every gtest of the workspace (catkin_add_gtest; not the rostests, which need a master) in
catkin_ws/build_sanitize with clang 14, -fsanitize=address,undefined (any UB is an error, leaks too),
-O2 and assertions on, then runs each binary once. A binary fails when a test fails or a sanitizer
reports; the reports are in catkin_ws/build_sanitize/sanitize_logs/. Ends with
"sanitize: N binaries, N clean, N failed". Slow on 2 cores: the build runs under nice.
-O2 rather than -O1: at -O1 perf showed a quarter of the time in ASan's checks of Eigen temporaries
that clang had not inlined. The instrumented code runs many times slower than the Release build (the
scene generator's tests most: 98 s in Release, well over 20 min instrumented), so the binaries run with
RETRIEVAL_TIME_SCALE=S: every planner budget and time guard lasts S times longer, and the planners
decide as in a Release build instead of running out of time (retrieval_planner/cancel.h).

  --package NAME  only this package's gtests
  --test NAME     only this gtest binary (e.g. test_session; repeat for more)
  --jobs N        build jobs (default 2)
  --parallel N    binaries run at once (default 1; 2 uses both cores of this machine)
  --time-scale S  RETRIEVAL_TIME_SCALE of the runs (default 30)
  --timeout S     seconds a binary may run before it counts as failed (default 3600; the scene
                  generator's tests need about two hours instrumented on a shared 2-core machine)
  --no-build      run the binaries already built
EOF2
}

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
package=""
tests=()
jobs=2
parallel=1
build=1
time_scale=30
timeout_s=3600
while [ $# -gt 0 ]; do
  case "$1" in
    --package) package="${2:?--package needs a name}"; shift ;;
    --test) tests+=("${2:?--test needs a gtest binary name}"); shift ;;
    --jobs) jobs="${2:?--jobs needs a number}"; shift ;;
    --parallel) [[ "${2:-}" =~ ^[1-9][0-9]*$ ]] || { echo "sanitize.sh: --parallel needs a positive number" >&2; exit 2; }
                parallel="$2"; shift ;;
    --time-scale) [[ "${2:-}" =~ ^[0-9]+([.][0-9]+)?$ ]] || { echo "sanitize.sh: --time-scale needs a number" >&2; exit 2; }
                  time_scale="$2"; shift ;;
    --timeout) [[ "${2:-}" =~ ^[1-9][0-9]*$ ]] || { echo "sanitize.sh: --timeout needs a number of seconds" >&2; exit 2; }
               timeout_s="$2"; shift ;;
    --no-build) build=0 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "sanitize.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done

# shellcheck source=clang_build.sh
source "$root/launch_scripts/clang_build.sh"
use_instrumented_libraries sanitize
flags="-O2 -fsanitize=address,undefined -fno-sanitize-recover=undefined"
build_dir="$root/catkin_ws/build_sanitize"
devel_dir="$root/catkin_ws/devel_sanitize"
if [ "$build" = 1 ]; then
  clang_build sanitize "$flags" "$jobs" -DCATKIN_ENABLE_TESTING=ON -- help > /dev/null ||
    { echo "sanitize.sh: configuring failed" >&2; exit 1; }
fi

# The gtests catkin registered: build_sanitize/<package>/CMakeFiles/run_tests_<package>_gtest_<name>.dir
gtests=()
while IFS= read -r dir; do
  pkg="$(basename "$(dirname "$(dirname "$dir")")")"
  name="$(basename "$dir" .dir)"
  name="${name#run_tests_"${pkg}"_gtest_}"
  { [ -z "$package" ] || [ "$pkg" = "$package" ]; } && { [ ${#tests[@]} = 0 ] || [[ " ${tests[*]} " == *" $name "* ]]; } &&
    gtests+=("$pkg/$name")
done < <(find "$build_dir" -mindepth 3 -maxdepth 3 -type d -path '*/CMakeFiles/run_tests_*_gtest_*.dir' | sort)
[ ${#gtests[@]} -gt 0 ] || { echo "sanitize.sh: no gtests found${package:+ in $package}${tests[*]:+ named ${tests[*]}}" >&2; exit 1; }

if [ "$build" = 1 ]; then
  clang_build sanitize "$flags" "$jobs" -DCATKIN_ENABLE_TESTING=ON -- "${gtests[@]#*/}" ||
    { echo "sanitize.sh: build failed" >&2; exit 1; }
fi

logs="$build_dir/sanitize_logs"
mkdir -p "$logs"
# Only this run's binaries lose their old logs: a run of some binaries, alone or beside another
# run, leaves the others' verdicts in place.
for t in "${gtests[@]}"; do rm -f "$logs/${t#*/}.log" "$logs/${t#*/}.verdict"; done
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export RETRIEVAL_TIME_SCALE="$time_scale"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/launch_scripts/lsan.supp:print_suppressions=0"
# Runs one gtest binary; its verdict line goes to $logs/<name>.verdict, the report excerpt after it.
run_one() {
  local pkg="${1%%/*}" name="${1#*/}"
  local binary="$devel_dir/lib/$pkg/$name" log="$logs/$name.log" start rc tests reports verdict
  start=$(date +%s)
  (cd "$root/catkin_ws/src/$pkg" && nice -n 10 timeout "$timeout_s" "$binary" --gtest_color=no) > "$log" 2>&1
  rc=$?
  tests=$(grep -oE '^\[==========\] [0-9]+ tests? from .* ran' "$log" | grep -oE '[0-9]+' | head -n 1)
  reports=$(grep -cE 'ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:' "$log")
  if [ "$rc" = 0 ] && [ "$reports" = 0 ]; then verdict=clean
  else verdict="FAILED (exit $rc, $reports sanitizer reports; $log)"; fi
  {
    echo "sanitize: $pkg/$name: ${tests:-?} tests, $(( $(date +%s) - start )) s: $verdict"
    [ "$verdict" = clean ] || grep -E 'ERROR: |runtime error:|SUMMARY|\[  FAILED  \]' "$log" | head -n 8
  } > "$logs/$name.verdict"
  cat "$logs/$name.verdict"
}

# At most $parallel binaries at once; each prints its verdict when it ends.
running=0
for t in "${gtests[@]}"; do
  if [ "$running" -ge "$parallel" ]; then wait -n; running=$((running - 1)); fi
  run_one "$t" &
  running=$((running + 1))
done
wait
clean=0 failed=0
for t in "${gtests[@]}"; do
  if head -n 1 "$logs/${t#*/}.verdict" 2>/dev/null | grep -q ': clean$'; then clean=$((clean + 1)); else failed=$((failed + 1)); fi
done
echo "sanitize: ${#gtests[@]} binaries, $clean clean, $failed failed"
[ "$failed" = 0 ]

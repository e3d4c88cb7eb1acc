#!/usr/bin/env bash
# Build the libFuzzer targets (clang 14, ASan + UBSan) and run each for a bounded time.
set -uo pipefail

usage() {
  cat <<'EOF2'
Usage: launch_scripts/fuzz.sh [--time SECONDS] [--target NAME] [--jobs N] [--no-build] [--junit FILE] [--help]

Builds src/retrieval_fuzz's targets in catkin_ws/build_fuzz with clang 14, libFuzzer, AddressSanitizer
and UndefinedBehaviorSanitizer (every library they call instrumented too), then runs each for
SECONDS (default 60) from its committed seed corpus (src/retrieval_fuzz/corpus/NAME); new inputs
accumulate in catkin_ws/build_fuzz/corpus_NAME. A crash stops that target and leaves its input in
catkin_ws/build_fuzz/artifacts_NAME/: add it to src/retrieval_fuzz/regressions/NAME/ (replayed by the
test_fuzz_replay_NAME gtest) with a named gtest where the bug was, and fix it.
Prints per target: execs, exec/s, coverage (edges), features, corpus size, crashes (crash, leak,
timeout, oom inputs) and slow units (over 10 s: counted, not failed); exits 1 on a crash.

  --time SECONDS  run time per target (default 60)
  --target NAME   one of scene_file, cloud, octomap (default: all three)
  --jobs N        build jobs (default 2)
  --no-build      use the binaries already built
  --junit FILE    also write the verdicts as JUnit XML (one test case per target; test.sh counts it)
EOF2
}

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds=60
targets=(scene_file cloud octomap)
jobs=2
build=1
junit=""
while [ $# -gt 0 ]; do
  case "$1" in
    --time) seconds="${2:?--time needs seconds}"; shift ;;
    --target) targets=("${2:?--target needs a name}"); shift ;;
    --jobs) jobs="${2:?--jobs needs a number}"; shift ;;
    --no-build) build=0 ;;
    --junit) junit="${2:?--junit needs a file}"; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "fuzz.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
for t in "${targets[@]}"; do
  [ -d "$root/src/retrieval_fuzz/corpus/$t" ] || { echo "fuzz.sh: no target '$t'" >&2; exit 2; }
done

# shellcheck source=clang_build.sh
source "$root/launch_scripts/clang_build.sh"
use_instrumented_libraries fuzz
build_dir="$root/catkin_ws/build_fuzz"
if [ "$build" = 1 ]; then
  clang_build fuzz "-O1 -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined" "$jobs" \
    -DRETRIEVAL_FUZZ=ON -DCATKIN_ENABLE_TESTING=OFF -- "${targets[@]/#/fuzz_}" ||
    { echo "fuzz.sh: build failed" >&2; exit 1; }
fi

status=0
cases=""
for t in "${targets[@]}"; do
  binary="$root/catkin_ws/devel_fuzz/lib/retrieval_fuzz/fuzz_$t"
  [ -x "$binary" ] || { echo "fuzz.sh: $binary not built" >&2; exit 1; }
  work="$build_dir/corpus_$t" artifacts="$build_dir/artifacts_$t" log="$build_dir/fuzz_$t.log"
  rm -rf "$artifacts"  # a crash of an earlier run is in its log; this run counts its own
  mkdir -p "$work" "$artifacts"
  # -rss_limit_mb: a single input may not make the target hold more than 2 GB; -timeout: nor run 10 s.
  nice -n 10 "$binary" -max_total_time="$seconds" -print_final_stats=1 -rss_limit_mb=2048 -timeout=10 \
    -artifact_prefix="$artifacts/" "$work" "$root/src/retrieval_fuzz/corpus/$t" > "$log" 2>&1
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
  last=$(grep -aE '^#[0-9]+' "$log" | tail -n 1)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<< "$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<< "$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\).*/\1/p' <<< "$last")
  # crash-, leak-, timeout-, oom- inputs fail the target; slow-unit- inputs (over 10 s, which on a
  # loaded machine can be the load's) are only counted: the 10 s -timeout decides what is too slow.
  crashes=$(find "$artifacts" -type f ! -name 'slow-unit-*' | wc -l)
  slow=$(find "$artifacts" -type f -name 'slow-unit-*' | wc -l)
  summary="fuzz $t: ${seconds} s, execs=${execs:-0} exec_per_s=${rate:-0} cov=${cov:-0} ft=${ft:-0} corpus=${corp:-0} crashes=$crashes slow_units=$slow"
  echo "$summary"
  cases+="  <testcase classname=\"retrieval_fuzz\" name=\"fuzz_$t\">"
  if [ "$rc" != 0 ] || [ "$crashes" != 0 ]; then
    cases+="<failure message=\"$summary (exit $rc); log $log\"/>"
    status=1
    echo "fuzz.sh: $t failed (exit $rc); log $log, inputs in $artifacts:" >&2
    grep -aE 'ERROR|SUMMARY|invariant|#[0-9]+ in ' "$log" | head -n 20 >&2
  fi
  cases+="</testcase>"$'\n'
done
if [ -n "$junit" ]; then
  mkdir -p "$(dirname "$junit")"
  printf '<?xml version="1.0" encoding="UTF-8"?>\n<testsuite name="fuzz">\n%s</testsuite>\n' "$cases" > "$junit"
fi
exit "$status"

#!/usr/bin/env bash
# The paper's Tables I and II in one command: retrieval_bench's front (src/retrieval_bench/scripts/bench)
# on the built workspace. Default: 100 generated scenes x every method of the two tables + the oracle,
# into bench_out/ (runs.csv, summary.json, tables.md, plots). `bench.sh --help` for the options,
# `bench.sh merge --out DIR SHARD...` to merge shards. Build first (launch_scripts/setup.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:$PATH"
[ -f "$root/catkin_ws/devel/setup.bash" ] || { echo "bench.sh: build first (launch_scripts/setup.sh)" >&2; exit 1; }
args=("$@")
set --  # setup.bash reads the positional arguments as its own (--help, --extend)
set +u  # ROS's setup files read unset variables
# shellcheck disable=SC1091
source "$root/catkin_ws/devel/setup.bash"
set -u
exec /usr/bin/python3 "$root/src/retrieval_bench/scripts/bench" "${args[@]}"

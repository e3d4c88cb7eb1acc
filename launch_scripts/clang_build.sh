# Sourced by fuzz.sh and sanitize.sh. clang_build: build catkin targets with clang 14 and
# instrumentation flags in a build space of their own (catkin_ws/build_<name>, devel_<name>), never
# touching the Release build.
# clang_build NAME "COMPILE_FLAGS" JOBS [CMAKE_ARGS...] -- [MAKE_TARGETS...]
# COMPILE_FLAGS carry the optimisation level (-O1, -O2) with the instrumentation.

clang_build() {
  local name="$1" flags="$2" jobs="$3"
  shift 3
  local cmake_args=()
  while [ $# -gt 0 ] && [ "$1" != -- ]; do cmake_args+=("$1"); shift; done
  [ "${1:-}" = -- ] && shift
  command -v clang++-14 > /dev/null || { echo "clang_build: clang++-14 missing (launch_scripts/setup.sh installs it)" >&2; return 1; }
  export PATH="/usr/bin:$PATH"
  local ws
  ws="$(cd "$(dirname "${BASH_SOURCE[0]}")/../catkin_ws" && pwd)"
  [ -L "$ws/src" ] || ln -sfn ../src "$ws/src"
  echo "clang_build: catkin_ws/build_$name ($jobs jobs, nice): ${*:-all}"
  # Assertions on (Eigen's bounds checks too), line tables for the sanitizers' stack traces.
  (cd "$ws" && CC=clang-14 CXX=clang++-14 nice -n 10 catkin_make --build "build_$name" \
    -DCATKIN_DEVEL_PREFIX="$ws/devel_$name" -DCMAKE_BUILD_TYPE=Instrumented \
    -DCMAKE_C_FLAGS_INSTRUMENTED="-gline-tables-only -fno-omit-frame-pointer $flags" \
    -DCMAKE_CXX_FLAGS_INSTRUMENTED="-gline-tables-only -fno-omit-frame-pointer $flags" \
    -DCMAKE_EXE_LINKER_FLAGS_INSTRUMENTED="$flags" -DCMAKE_SHARED_LINKER_FLAGS_INSTRUMENTED="$flags" \
    -DCMAKE_MODULE_LINKER_FLAGS_INSTRUMENTED="$flags" \
    -DPYTHON_EXECUTABLE=/usr/bin/python3 "${cmake_args[@]}" -j"$jobs" "$@" 2>&1 |
    grep --line-buffered -vE '^\[ *[0-9]+%\] (Built target|Linking)|^-- ' ; exit "${PIPESTATUS[0]}")
}

# use_instrumented_libraries NAME: the binaries about to run load devel_NAME's libraries, not the
# Release ones a sourced devel/setup.bash puts on LD_LIBRARY_PATH (searched before the binaries'
# RUNPATH: once, fuzz runs under test.sh loaded the Release libraries and only the targets' own
# files were instrumented). LD_PRELOAD goes: a sanitizer's runtime must be the first library
# loaded, and test.sh preloads the loopback shim.
use_instrumented_libraries() {
  local ws
  ws="$(cd "$(dirname "${BASH_SOURCE[0]}")/../catkin_ws" && pwd)"
  unset LD_PRELOAD
  export LD_LIBRARY_PATH="$ws/devel_$1/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
}

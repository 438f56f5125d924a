#!/usr/bin/env bash
# Builds graspkit with its tests (warnings in its own code are errors) and runs them under CTest. With
# --sanitize: a separate build (build-sanitize/) under AddressSanitizer and UndefinedBehaviorSanitizer. Needs the
# packages of scripts/setup.sh.
set -euo pipefail
cd "$(dirname "$0")/.."

dir=build
flags=(-DCMAKE_BUILD_TYPE=Release -DGRASPKIT_WERROR=ON)
if [ "${1:-}" = "--sanitize" ]; then
  dir=build-sanitize
  # Warnings stay warnings here: with the sanitizers' instrumentation GCC warns of maybe-uninitialized values
  # inside CGAL's headers (Side_of_triangle_mesh); the build above holds graspkit's own code to -Werror.
  flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRASPKIT_SANITIZE=ON -DGRASPKIT_BUILD_BENCHMARKS=OFF -DGRASPKIT_WERROR=OFF
         -DGRASPKIT_BUILD_PYTHON=OFF)  # an instrumented extension would need the sanitizers preloaded into python
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
fi
cmake -S . -B "$dir" "${flags[@]}" -DGRASPKIT_BUILD_TESTS=ON >/dev/null
cmake --build "$dir" -j"$(nproc)"
ctest --test-dir "$dir" -j"$(nproc)" --output-on-failure

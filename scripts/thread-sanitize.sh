#!/usr/bin/env bash
# The thread-safety check: a clang build under ThreadSanitizer (build-tsan/) of the test programs that
# call the libraries from several threads, and the tests tagged [threads] run in it: legs planned on
# several threads at once against one grid world, grid and mesh fleets searched on four threads, a
# scene's tiles queried (loaded, evicted) by four threads at once, tiles built by several workers. Any data race
# reported fails it. (What may be called from several threads: docs/ARCHITECTURE.md, "Threads".)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --dev
CC=clang CXX=clang++ cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Release -DHANGARPLAN_TSAN=ON > /dev/null
cmake --build build-tsan -j"$(nproc)" --target planning_tests geometry_tests
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1"
for tests in planning_tests geometry_tests; do
  echo "== $tests [threads] under ThreadSanitizer"
  "build-tsan/tests/$tests" "[threads]"
done

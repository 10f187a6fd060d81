#!/usr/bin/env bash
# The reliability checks: one clang build of everything under AddressSanitizer and
# UndefinedBehaviorSanitizer (build-fuzz/), the whole test suite run in it, then each libFuzzer target
# for a bounded time from its seed corpus. Any sanitizer report, test failure or fuzz crash fails it.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-30}"
bash scripts/install-deps.sh --dev
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DHANGARPLAN_FUZZ=ON > /dev/null
cmake --build build-fuzz -j"$(nproc)"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
echo "== the test suite under AddressSanitizer and UndefinedBehaviorSanitizer"
ctest --test-dir build-fuzz --output-on-failure -j2

root=$(pwd)
for target in scenario heights mesh_import plan_reader cityjson tile_manifest; do
  corpus="tests/fuzz/corpus/${target%_import}"
  [ "$target" = plan_reader ] && corpus=tests/fuzz/corpus/plan
  # Everything a run writes (its growing corpus, crash units, the reports of mesh-import children,
  # which assimp may crash on purpose-built files) stays in a scratch folder, not in the checkout.
  scratch=$(mktemp -d)
  mkdir "$scratch/corpus"
  cp "$corpus"/* "$scratch/corpus/"
  echo "== fuzz_$target for ${seconds} s (seed corpus $corpus)"
  set +e
  (cd "$scratch" && "$root/build-fuzz/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -print_final_stats=1 -close_fd_mask=3 \
     -artifact_prefix="$scratch/" corpus > "$scratch/log" 2>&1)
  status=$?
  set -e
  grep -E "stat::number_of_executed_units|stat::new_units_added" "$scratch/log" || true
  if [ "$status" -ne 0 ]; then
    tail -n 60 "$scratch/log"
    echo "fuzz_$target failed (exit $status)"
    rm -rf "$scratch"
    exit 1
  fi
  rm -rf "$scratch"
done

#!/usr/bin/env bash
# Runs every Google Benchmark target of a build, 5 repetitions, medians only.
set -euo pipefail
BUILD=${1:-build/release}
for b in "$BUILD"/tests/bench/bench_*; do
  [ -x "$b" ] || continue
  echo "== $(basename "$b")"
  "$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true --benchmark_display_aggregates_only=true
done

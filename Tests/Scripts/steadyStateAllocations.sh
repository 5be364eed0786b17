#!/usr/bin/env bash
# A steady-state frame of the default match allocates nothing: the benchmark binary's counting
# operator new (Tests/Benchmarks/AllocationCounter) over 3,000 steps after a minute of play.
# Anything that allocates in every frame of every robot gives 10 or more per behaviour frame; the
# bound of 1 leaves room for the rare growth of a vector's capacity to a new maximum.
# Usage: steadyStateAllocations.sh MCSDA_BENCHMARKS
set -euo pipefail
json="$("$1" --benchmark_filter='^SteadyStateAllocations' --benchmark_format=json)"
perFrame="$(printf '%s\n' "$json" | grep -o '"perBehaviourFrame": [0-9.e+-]*' | head -1 | awk '{ print $2 }')"
[ -n "$perFrame" ] || { echo "no perBehaviourFrame in the benchmark's output" >&2; exit 1; }
awk -v n="$perFrame" 'BEGIN { exit !(n < 1) }' || { echo "steady-state allocations: $perFrame per behaviour frame (at most 1 expected)" >&2; exit 1; }
awk -v n="$perFrame" 'BEGIN { printf "steady-state allocations: %.3f per behaviour frame\n", n }'

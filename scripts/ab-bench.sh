#!/usr/bin/env bash
# Compares two builds of a Google Benchmark program (two copies of build/bench/phong_render_bench,
# say) on a host whose speed drifts: both run at the same time, one pinned to each of the first
# two cores, then swapped, ROUNDS times, so each sees the same host at the same moment. Prints,
# per benchmark and build, the fastest and the median of all repetitions (in the benchmark's
# own time unit: ms for the render benchmarks).
# Usage: scripts/ab-bench.sh A B [ROUNDS] [FILTER]
#   e.g. scripts/ab-bench.sh /tmp/before/phong_render_bench build/bench/phong_render_bench 4 \
#          '(sphere100k|bunny)/gouraud/threads:1/samples:1'
# Only one-thread benchmarks make sense here (each build has one core). The two runs share the
# memory bus and the last-level cache, so absolute times are slower than alone: compare A with B.
set -euo pipefail
[ $# -ge 2 ] || { sed -n '2,11p' "$0" >&2; exit 2; }
a=$1 b=$2 rounds=${3:-3} filter=${4:-'(sphere100k|bunny)/gouraud/threads:1/samples:1'}
[ -x "$a" ] && [ -x "$b" ] || { echo "ab-bench: $a and $b must be programs" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# One run of build $1 (labelled $3) on core $2, its repetitions appended to $out/$3.
run() {
  taskset -c "$2" "$1" --benchmark_filter="$filter" --benchmark_repetitions=7 \
      --benchmark_format=csv 2> /dev/null |
    awk -F, -v label="$3" '$1 ~ /^"/ && $1 !~ /_(mean|median|stddev|cv)"$/ {
      gsub(/"|\/min_time:[0-9.]*/, "", $1); print label, $1, $3 }' >> "$out/$3"
}
for _ in $(seq "$rounds"); do
  run "$a" 0 A & run "$b" 1 B & wait
  run "$a" 1 A & run "$b" 0 B & wait
done
cat "$out/A" "$out/B" | /usr/bin/python3 -c '
import collections, statistics, sys
times = collections.defaultdict(list)
for line in sys.stdin:
    label, name, ms = line.split()
    times[(name, label)].append(float(ms))
for (name, label), v in sorted(times.items()):
    print(f"{name:48s} {label} n {len(v):3d} fastest {min(v):7.2f} median {statistics.median(v):7.2f}")
'

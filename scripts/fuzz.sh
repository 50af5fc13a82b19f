#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, ASan + UBSan, fuzz/) into build-fuzz/ and runs each for
# SECONDS (default 45), one after another on one core. Exits non-zero if any target finds a
# crash, sanitizer report, hang (10 s by default), leak, memory blow-up (1 GiB) or broken loader
# promise; the input is kept in build-fuzz/findings/<target>/. Prints CPU seconds, executions
# and coverage per target.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]     e.g. scripts/fuzz.sh 3600 obj scene
# Corpora grow in build-fuzz/corpus/<target>/ and are reused by the next run.
# PHONG_JOBS sets the build (and test) job count; default: every core.
# PHONG_FUZZ_TIMEOUT (seconds, default 10) is libFuzzer's hang limit per input. It is wall-clock
# time: on a machine shared with other work a fuzzer can wait that long for a core, so long
# campaigns beside other work use a larger one (e.g. 120) to tell hangs from waiting.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-45}
[ $# -gt 0 ] && shift
all_targets=(obj mtl ply_ascii ply_binary_little_endian ply_binary_big_endian stl gltf glb scene png texture vector image_size)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${all_targets[@]}")

./scripts/install-deps.sh
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPHONG_BUILD_FUZZERS=ON -DPHONG_BUILD_TESTS=OFF -DPHONG_BUILD_BENCHMARKS=OFF -DPHONG_BUILD_PYTHON=OFF > /dev/null
cmake --build build-fuzz --target phong_fuzzers --parallel "${PHONG_JOBS:-$(nproc)}"
# Seeds in a directory of this run's own: campaigns run several fuzz.sh at once in one tree.
seeds=$(mktemp -d build-fuzz/seeds.XXXXXX)
trap 'rm -rf "$seeds"' EXIT
fuzz/gather-seeds.sh "$seeds" > /dev/null

# Stack traces with function names and lines in the logs.
symbolizer=/usr/lib/llvm-14/bin/llvm-symbolizer
[ -x "$symbolizer" ] && export ASAN_SYMBOLIZER_PATH=$symbolizer

dict_of() { case "$1" in ply_*) echo ply ;; glb) echo gltf ;; *) echo "$1" ;; esac; }
max_len_of() {
  case "$1" in
    vector) echo 256 ;; image_size) echo 64 ;; mtl | scene) echo 16384 ;; *) echo 65536 ;;
  esac
}

failed=()
summary=$(printf '%-26s %-7s %6s %12s %9s %7s %8s %7s\n' target result "cpu s" executions "exec/s" cov features corpus)
for t in "${targets[@]}"; do
  mkdir -p "build-fuzz/corpus/$t" "build-fuzz/findings/$t" build-fuzz/logs
  log=build-fuzz/logs/$t.log
  echo "fuzz: $t for ${seconds} s"
  status=0
  # CPU seconds the target got (user + system): on a shared machine far less than the wall time.
  TIMEFORMAT='%U %S'
  { time ASAN_OPTIONS=abort_on_error=0:detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
      "build-fuzz/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout="${PHONG_FUZZ_TIMEOUT:-10}" -rss_limit_mb=1024 \
      -max_len="$(max_len_of "$t")" -dict="fuzz/dict/$(dict_of "$t").dict" -print_final_stats=1 \
      -artifact_prefix="build-fuzz/findings/$t/" \
      "build-fuzz/corpus/$t" "fuzz/seeds/$t" "$seeds/$t" > "$log" 2>&1 || status=$?; } \
    2> "build-fuzz/logs/$t.cpu"
  cpu=$(awk '{printf "%.0f", $1 + $2}' "build-fuzz/logs/$t.cpu")
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+.*cov: ' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<< "$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<< "$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\/[0-9a-zA-Z]*\).*/\1/p' <<< "$last")
  result=ok
  if [ "$status" -ne 0 ]; then
    result=FOUND
    failed+=("$t")
    echo "fuzz: $t found a problem (exit $status); log: $log" >&2
    grep -E 'ERROR|SUMMARY|broken promise|runtime error|Test unit written' "$log" | head -8 >&2 || true
  fi
  summary+=$'\n'$(printf '%-26s %-7s %6s %12s %9s %7s %8s %7s' "$t" "$result" "${cpu:-?}" "${execs:-?}" "${rate:-?}" \
                    "${cov:-?}" "${ft:-?}" "${corp:-?}")
done

echo "$summary"
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in: ${failed[*]} (inputs in build-fuzz/findings/)" >&2
  exit 1
fi

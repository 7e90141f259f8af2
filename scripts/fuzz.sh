#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs each for SECONDS (default
# 60). Prints executions reached per target; a crash fails the script and
# leaves the reproducer in build-fuzz/findings/.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-60}
B=${FUZZ_BUILD_DIR:-build-fuzz}
CC=clang CXX=clang++ cmake -S . -B "$B" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCADSEG_FUZZ=ON \
  -DCADSEG_TESTS=OFF -DCADSEG_BENCH=OFF -DCADSEG_OCCT=OFF -DCADSEG_PYTHON=OFF >/dev/null
cmake --build "$B" -j"$(nproc)" --target cadseg_fuzz_targets
mkdir -p "$B/findings"
status=0
for f in "$B"/fuzz/fuzz_*; do
  [ -x "$f" ] || continue
  name=$(basename "$f")
  corpus="$B/corpus/$name"
  mkdir -p "$corpus"
  seeds="fuzz/seeds/${name#fuzz_}"
  log="$B/$name.log"
  args=(-max_total_time="$SECONDS_EACH" -rss_limit_mb=2048 -timeout=20 -artifact_prefix="$B/findings/$name-" -print_final_stats=1)
  [ -d "$seeds" ] && dirs=("$corpus" "$seeds") || dirs=("$corpus")
  if "$f" "${args[@]}" "${dirs[@]}" >"$log" 2>&1; then
    execs=$(grep -E "stat::number_of_executed_units" "$log" | awk '{print $2}')
    echo "fuzz: $name: ${execs:-?} executions in ${SECONDS_EACH}s, no finding"
  else
    echo "fuzz: $name: FINDING (see $log and $B/findings/)"
    tail -40 "$log"
    status=1
  fi
done
exit $status

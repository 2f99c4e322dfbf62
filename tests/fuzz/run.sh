#!/usr/bin/env bash
# Runs each libFuzzer target of tests/fuzz for a fixed time on a scratch copy of its seed
# corpus and fails on the first crash, hang (> 60 s per input: the machine may be loaded), leak or sanitizer report.
#   tests/fuzz/run.sh [SECONDS_PER_TARGET] [BUILD_DIR] [TARGETS...]
# Defaults: 15 s each (make fuzz; CI, make test-fuzz, passes 5), build-fuzz, all five targets. Builds
# the targets first (cmake --preset fuzz). Prints one "target: N runs" line per target.
set -euo pipefail
cd "$(dirname "$0")/../.."
secs=${1:-15}
build=${2:-build-fuzz}
shift $(( $# > 2 ? 2 : $# ))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(pddl ltlf scenario prism view)
if [ "$build" = build-fuzz ]; then
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz -j "${JOBS:-2}" >/dev/null
fi
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
status=0
for t in "${targets[@]}"; do
  mkdir -p "$scratch/$t"
  log="$scratch/$t.log"
  # New inputs go to the scratch dir (first corpus argument); the seeds stay untouched.
  if ! "$build/tests/fuzz/fuzz_$t" -max_total_time="$secs" -timeout=60 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$scratch/$t-" "$scratch/$t" "tests/fuzz/corpus/$t" \
      >"$log" 2>&1; then
    echo "fuzz_$t: FAILED (reproducer below; add it to tests/fuzz/corpus/$t after the fix)"
    grep -E "ERROR|SUMMARY|Test unit written" "$log" || tail -20 "$log"
    for f in "$scratch/$t"-*; do [ -e "$f" ] && cp "$f" . && echo "kept ./$(basename "$f")"; done
    status=1
    continue
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  echo "fuzz_$t: $runs runs in ${secs} s, no crash"
done
exit $status

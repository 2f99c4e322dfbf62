#!/bin/bash
# Symbolic vs explicit min-max, CPU seconds (user + sys) of the whole `quasar solve`
# pipeline, one run at a time (issue 18). Usage:
#   bench/scale/sym_vs_explicit.sh BINARY[,BINARY2...] [REPEATS]
# Worlds: the kitchen example, varying_boxes p03/p04, varying_locs p08/p09, and generated
# 5/6-box worlds (4 robot + 4 human places, seed 1). Engines: compact explicit VI, symbolic
# VI, symbolic cost-layered. Several binaries run interleaved, so a before/after pair sees
# the same load. Prints: world engine binary cpu_s value. WORLDS="a.json b.json" replaces
# the list; TIMEOUT (wall s per run, default 300).
set -u
bins=$1
reps=${2:-1}
root=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
first=${bins%%,*}
for b in 5 6; do
  "$first" generate --boxes $b --robot-locations 4 --human-locations 4 --seed 1 --out "$tmp/g$b" >/dev/null
done
worlds=${WORLDS:-"$root/examples/kitchen/scenario.json $root/examples/iros23/varying_boxes/p03.json
  $root/examples/iros23/varying_boxes/p04.json $root/examples/iros23/varying_locs/p08.json
  $root/examples/iros23/varying_locs/p09.json $tmp/g5/scenario.json $tmp/g6/scenario.json"}
engines=("--engine explicit --explicit-store compact" "--engine symbolic"
  "--engine symbolic --algorithm cost-layered")
names=(compact sym-vi sym-layered)
for w in $worlds; do
  for i in 0 1 2; do
    for r in $(seq "$reps"); do
      for bin in ${bins//,/ }; do
        out=$( { /usr/bin/time -f 'CPU %U %S' "$bin" solve "$w" --json --timeout "${TIMEOUT:-300}" \
          ${engines[$i]} 2>&1 >"$tmp/out.json"; } | grep '^CPU')
        val=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1])).get('value'))" \
          "$tmp/out.json" 2>/dev/null || echo error)
        cpu=$(echo "$out" | awk '{printf "%.2f", $2 + $3}')
        echo "$(basename "$(dirname "$w")")/$(basename "$w" .json) ${names[$i]} $bin $cpu $val"
      done
    done
  done
done

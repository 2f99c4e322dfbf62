#!/usr/bin/env bash
# Admissible, admissible-winning and best-effort strategies on the IROS'23 instances and
# ARIA LAB (the explicit product as a turn-based game, B = ceil(1.25 x min budget)): CPU
# seconds (user + sys), peak RSS, the unrolled graph (state, cost so far <= B) and the
# positions of the permissive strategy. The whole `quasar solve` pipeline, no --verify.
#   usage: bench/synth/admissible_sweep.sh [path/to/quasar] [instance-filter]
set -euo pipefail
here="$(cd "$(dirname "$0")/../.." && pwd)"
quasar="${1:-$here/build/quasar}"
filter="${2:-}"
instances=(iros23/simple_problem.json)
for f in "$here"/examples/iros23/varying_boxes/p0*.json "$here"/examples/iros23/varying_locs/p0*.json; do
  instances+=("${f#"$here"/examples/}")
done
instances+=(aria-lab/scenario.json)
printf '%-28s %-19s %4s %6s %9s %9s %8s %8s\n' instance objective B value unrolled positions "cpu [s]" "RSS [MB]"
for inst in "${instances[@]}"; do
  [[ -n "$filter" && "$inst" != *"$filter"* ]] && continue
  for obj in admissible admissible-winning best-effort; do
    out="$(mktemp)"
    tim="$(mktemp)"
    /usr/bin/time -f '%U %S %M' -o "$tim" "$quasar" solve "$here/examples/$inst" --objective "$obj" \
      --json >"$out" 2>/dev/null || true
    read -r u s m <"$tim" || true
    python3 - "$out" "$inst" "$obj" "${u:-0}" "${s:-0}" "${m:-0}" <<'PY'
import json, sys
path, inst, obj, u, s, m = sys.argv[1:]
try:
    j = json.load(open(path))
    b, v = j["budget"], j["value"]
    un, pos = j["graph_of_utility"]["states"], j["admissible"]["positions"]
except Exception:
    b = v = un = pos = "?"
print(f"{inst:28s} {obj:19s} {b!s:>4} {v!s:>6} {un!s:>9} {pos!s:>9} {float(u)+float(s):8.2f} {int(m)/1024:8.0f}")
PY
    rm -f "$out" "$tim"
  done
done

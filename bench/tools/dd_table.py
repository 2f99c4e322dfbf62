#!/usr/bin/env python3
"""Turn `dd_bench --json` output (one object per line, stdin or files) into the markdown
tables of docs/benchmarks.md: one table per benchmark, one row per n."""
import json
import sys


def fmt(v, digits=3):
    if v is None:
        return "–"
    if isinstance(v, float):
        return f"{v:.{digits}f}"
    return str(v)


def main(paths):
    rows = []
    for path in paths or ["-"]:
        f = sys.stdin if path == "-" else open(path)
        for line in f:
            line = line.strip()
            if line.startswith("{"):
                rows.append(json.loads(line))
    by_bench = {}
    for r in rows:
        by_bench.setdefault(r["bench"], []).append(r)
    for bench, rs in by_bench.items():
        print(f"#### {bench}\n")
        print("| n | ours s | BuDDy s | ratio | checked | our peak nodes | our nodes created | our GCs | cache hit rate |")
        print("|---:|---:|---:|---:|:---|---:|---:|---:|---:|")
        for r in sorted(rs, key=lambda r: r["n"]):
            count_key = next(k for k in ("solutions", "states", "sum_dist") if k in r)
            count = r[count_key]
            count_s = f"{count:.6g}" if isinstance(count, float) and count > 1e9 else fmt(int(count) if count is not None else None)
            checked = f"{count_key} {count_s} {'ok' if r['ok'] else 'WRONG'}"
            hit = r.get("ours_cache_hit_rate")
            print(f"| {r['n']} | {fmt(r['ours_s'])} | {fmt(r['buddy_s'])} | {fmt(r['ratio'], 2)} | {checked} | "
                  f"{fmt(int(r['ours_peak_live'])) if 'ours_peak_live' in r else '–'} | "
                  f"{fmt(int(r['ours_nodes_created'])) if 'ours_nodes_created' in r else '–'} | "
                  f"{fmt(int(r['ours_gcs'])) if 'ours_gcs' in r else '–'} | "
                  f"{f'{100 * hit:.1f} %' if hit is not None else '–'} |")
        print()


if __name__ == "__main__":
    main(sys.argv[1:])

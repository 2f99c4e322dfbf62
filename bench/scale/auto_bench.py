#!/usr/bin/env python3
"""`--engine auto` against the best engine, point by point (issue 18).

For every min-max and regret point of the figures' sweeps (bench/figures/figures.py) and a
few worlds of the examples and tests, runs `quasar solve` with auto (no engine named) and
with every registry row that was ever the fastest on such a point (min-max: explicit
compact, explicit Dijkstra, symbolic cost-layered and symbolic vi monolithic; regret: regret
fast and regret symbolic), each in its own process under a CPU and memory cap, and prints
one line per point: auto's CPU seconds, its pick, the best row's, and the ratio auto / best
(times under --floor-seconds, default 0.05, count as 0.05: process start-up noise).
Exits 1 if a ratio exceeds --max-ratio (default 2) or an engine's value differs from
another's.

  bench/scale/auto_bench.py --quasar build/quasar [--quick] [--cap-seconds 60]
      [--csv out.csv] [--only minmax_locs,...]

CPU time (user + sys of the child) is the measure; on a shared machine compare within one
run (docs/benchmarks.md, "--engine auto").
"""
import argparse
import csv
import json
import os
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "bench" / "figures"))
import figures  # noqa: E402  (run_capped, the sweeps' worlds)

EX = ROOT / "examples"
MINMAX_ROWS = {
    "explicit compact": ["--engine", "explicit", "--explicit-store", "compact"],
    "explicit dijkstra": ["--engine", "explicit", "--algorithm", "dijkstra"],
    "symbolic cost-layered": ["--engine", "symbolic", "--algorithm", "cost-layered"],
    "symbolic monolithic": ["--engine", "symbolic", "--tr", "monolithic"],
}
REGRET_ROWS = {
    "regret fast": ["--engine", "explicit", "--algorithm", "fast"],
    "regret symbolic": ["--engine", "symbolic", "--tr", "monolithic"],
}


def points(gen, quick):
    """(sweep, name, scenario args, rows) for every point."""
    out = []
    locs = figures.VARYING_LOCS[:3] if quick else figures.VARYING_LOCS
    boxes = figures.VARYING_BOXES[:2] if quick else figures.VARYING_BOXES
    for f, _ in locs:
        out.append(("minmax_locs", f"varying_locs/{f}",
                    [str(EX / "iros23" / "varying_locs" / f"{f}.json")], MINMAX_ROWS))
    for f, _ in boxes:
        out.append(("minmax_boxes", f"varying_boxes/{f}",
                    [str(EX / "iros23" / "varying_boxes" / f"{f}.json")], MINMAX_ROWS))
    if not quick:
        for human in (24, 28):
            out.append(("minmax_locs", f"generated 3x(4+{human})", [gen(3, 4, human)],
                        MINMAX_ROWS))
        out.append(("minmax_boxes", "generated 7x(4+4)", [gen(7, 4, 4)], MINMAX_ROWS))
    p00 = str(EX / "iros23" / "varying_locs" / "p00.json")
    for b in ([24, 48] if quick else [24, 30, 36, 42, 48, 56, 64, 72, 80]):
        out.append(("regret_budget", f"varying_locs/p00 B={b}",
                    [p00, "--objective", "regret", "--budget", str(b)], REGRET_ROWS))
    for f, n in locs:
        if n <= 20:
            out.append(("regret_locs", f"varying_locs/{f} B=25",
                        [str(EX / "iros23" / "varying_locs" / f"{f}.json"), "--objective",
                         "regret", "--budget", "25"], REGRET_ROWS))
    for f, _ in boxes:
        out.append(("regret_boxes", f"varying_boxes/{f}",
                    [str(EX / "iros23" / "varying_boxes" / f"{f}.json"), "--objective",
                     "regret", "--reg-factor", "1.25"], REGRET_ROWS))
    # Worlds of the examples and the tests.
    for s in ("kitchen/scenario.json", "aria-lab/scenario.json", "iros23/simple_problem.json"):
        out.append(("examples", s, [str(EX / s)], MINMAX_ROWS))
    for d in ("games", "bounded", "regret"):
        for s in sorted((EX / "tests" / d).glob("*.json"))[: (1 if quick else 3)]:
            rows = REGRET_ROWS if d == "regret" else MINMAX_ROWS
            out.append(("tests", f"tests/{d}/{s.name}", [str(s)], rows))
    return out


def run(quasar, args, cap_s, cap_mb):
    cmd = [quasar, "solve", *args, "--json"]
    status, cpu, _, out, err, _ = figures.run_capped(cmd, cap_s, cap_mb)
    j = None
    if status in ("ok", "lost"):
        try:
            j = json.loads(out.strip().splitlines()[-1])
        except (ValueError, IndexError):
            status = "error"
    return status, cpu, j, err


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quasar", default=str(ROOT / "build" / "quasar"))
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--cap-seconds", type=float, default=60)
    ap.add_argument("--cap-mb", type=float, default=4096)
    ap.add_argument("--max-ratio", type=float, default=2.0)
    ap.add_argument("--floor-seconds", type=float, default=0.05,
                    help="CPU times below this count as this (start-up noise)")
    ap.add_argument("--only", default="", help="comma-separated sweeps")
    ap.add_argument("--csv", default="")
    a = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="quasar-auto-"))

    def gen(boxes, robot, human):
        out = work / f"g{boxes}-{robot}-{human}"
        if not (out / "scenario.json").exists():
            r = figures.subprocess.run(
                [a.quasar, "generate", "--boxes", str(boxes), "--robot-locations", str(robot),
                 "--human-locations", str(human), "--seed", "1", "--out", str(out)],
                capture_output=True, text=True)
            if r.returncode:
                raise SystemExit(f"auto_bench: generate failed: {r.stderr.strip()}")
        return str(out / "scenario.json")

    only = set(filter(None, a.only.split(",")))
    rows_out, bad = [], []
    for sweep, name, args, rows in points(gen, a.quick):
        if only and sweep not in only:
            continue
        st, cpu, j, err = run(a.quasar, args, a.cap_seconds, a.cap_mb)
        pick = (j or {}).get("engine_choice") or {}
        values = {}
        if j is not None:
            values["auto"] = j.get("value")
        best_label, best_cpu = None, None
        for label, flags in rows.items():
            rs, rc, rj, _ = run(a.quasar, [*args, *flags], a.cap_seconds, a.cap_mb)
            if rs != "ok" or rj is None:
                continue
            values[label] = rj.get("value")
            if best_cpu is None or rc < best_cpu:
                best_label, best_cpu = label, rc
        # Below the floor a process's start-up dominates: times are compared from there.
        floor = a.floor_seconds
        ratio = (max(cpu, floor) / max(best_cpu, floor) if st == "ok" and best_cpu is not None
                 else float("inf"))
        agree = len(set(map(str, values.values()))) <= 1
        line = (f"{sweep:13} {name:28} auto {st} {cpu:7.3f}s [{pick.get('solver', '-')}] "
                f"best {best_label} {best_cpu if best_cpu is not None else float('nan'):7.3f}s "
                f"ratio {ratio:5.2f}" + ("" if agree else f" VALUES DIFFER {values}"))
        print(line, flush=True)
        rows_out.append({"sweep": sweep, "name": name, "auto_status": st,
                         "auto_cpu_s": f"{cpu:.3f}", "auto_solver": pick.get("solver", ""),
                         "best": best_label or "", "best_cpu_s":
                         "" if best_cpu is None else f"{best_cpu:.3f}",
                         "ratio": f"{ratio:.2f}", "values_agree": agree})
        if ratio > a.max_ratio or not agree:
            bad.append(name)
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows_out[0].keys()))
            w.writeheader()
            w.writerows(rows_out)
    load = os.getloadavg()[0]
    print(f"auto_bench: {len(rows_out)} points, worst ratio "
          f"{max(float(r['ratio']) for r in rows_out):.2f}, load average {load:.1f}")
    if bad:
        print(f"auto_bench: over {a.max_ratio}x or disagreeing: {', '.join(bad)}",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

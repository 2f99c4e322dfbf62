#!/usr/bin/env python3
"""Robot types against human types (issue 23): the winning (min-max), admissible,
best-effort and regret robots on ARIA LAB, each played `--simulate N` times against every
human type of `quasar solve --simulate` (adversarial, cooperative, random, epsilon-greedy).
Writes docs/figures/robot_types.csv and robot_types.svg/.png: mean cost and success rate
per human type, one bar per robot type.

    /usr/bin/python3 bench/figures/robot_types.py [--quick] [--quasar build/quasar]

--quick: simple_problem instead of ARIA LAB and 20 plays (the test's run).
"""

import argparse
import csv
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
ROBOTS = [("winning", ["--objective", "minmax"]),
          ("admissible", ["--objective", "admissible"]),
          ("best-effort", ["--objective", "best-effort"]),
          ("regret", ["--objective", "regret"])]
HUMANS = ["adversarial", "cooperative", "random", "epsilon-greedy"]


class FigureError(Exception):
    pass


def rows_of(robot, result):
    """The CSV rows of one `solve --json --simulate N` result: one per human type."""
    sim = result.get("simulation")
    if not isinstance(sim, dict) or sim.get("format") != "quasar-simulation/1":
        raise FigureError(f"{robot}: no quasar-simulation/1 block in the result")
    rows = []
    for h in sim.get("humans", []):
        if h.get("human") not in HUMANS:
            raise FigureError(f"{robot}: unknown human type {h.get('human')!r}")
        runs, succ = int(h["runs"]), int(h["successes"])
        if runs <= 0 or not 0 <= succ <= runs:
            raise FigureError(f"{robot}/{h['human']}: {succ} successes of {runs} runs")
        rows.append({"robot": robot, "human": h["human"], "runs": runs, "successes": succ,
                     "success_rate": succ / runs,
                     "mean_cost": "" if h.get("mean_cost") is None else float(h["mean_cost"])})
    if sorted(r["human"] for r in rows) != sorted(HUMANS):
        raise FigureError(f"{robot}: expected one row per human type, got "
                          f"{[r['human'] for r in rows]}")
    return rows


def run_robot(quasar, scenario, robot, flags, plays, seed):
    cmd = [str(quasar), "solve", str(scenario), *flags, "--simulate", str(plays), "--seed",
           str(seed), "--json"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=1800)
    if p.returncode not in (0, 2):  # 2: no winning strategy — still simulated
        raise FigureError(f"{' '.join(cmd)} failed ({p.returncode}): {p.stderr.strip()}")
    return rows_of(robot, json.loads(p.stdout))


def write_csv(rows, path):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["robot", "human", "runs", "successes",
                                          "success_rate", "mean_cost"])
        w.writeheader()
        w.writerows(rows)


def plot(rows, title, out_stem):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    robots = [r for r, _ in ROBOTS]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    width = 0.8 / len(robots)
    for k, robot in enumerate(robots):
        by = {r["human"]: r for r in rows if r["robot"] == robot}
        xs = [i + (k - (len(robots) - 1) / 2) * width for i in range(len(HUMANS))]
        cost = [by[h]["mean_cost"] if by[h]["mean_cost"] != "" else 0 for h in HUMANS]
        rate = [by[h]["success_rate"] for h in HUMANS]
        axes[0].bar(xs, cost, width, label=robot)
        axes[1].bar(xs, rate, width, label=robot)
    for ax, label in zip(axes, ["mean cost of the successful plays", "success rate"]):
        ax.set_xticks(range(len(HUMANS)), HUMANS)
        ax.set_ylabel(label)
    axes[1].set_ylim(0, 1.05)
    axes[0].legend()
    fig.suptitle(title)
    fig.tight_layout()
    for ext in ("svg", "png"):
        fig.savefig(f"{out_stem}.{ext}")
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--quasar", default=str(ROOT / "build" / "quasar"))
    ap.add_argument("--plays", type=int, default=None)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default=str(ROOT / "docs" / "figures"))
    a = ap.parse_args(argv)
    scenario = ROOT / "examples" / ("iros23/simple_problem.json" if a.quick
                                    else "aria-lab/scenario.json")
    plays = a.plays or (20 if a.quick else 500)
    rows = []
    for robot, flags in ROBOTS:
        rows += run_robot(a.quasar, scenario, robot, flags, plays, a.seed)
    out = Path(a.out)
    write_csv(rows, out / "robot_types.csv")
    plot(rows, f"robot types against human types ({scenario.parent.name}/{scenario.name}, "
               f"{plays} plays each)", str(out / "robot_types"))
    print(f"wrote {out / 'robot_types.csv'} and robot_types.svg/.png ({len(rows)} rows)")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except FigureError as e:
        print(f"robot_types.py: {e}", file=sys.stderr)
        sys.exit(1)

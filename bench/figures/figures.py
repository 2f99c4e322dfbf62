#!/usr/bin/env python3
"""The paper's experiments as one command: sweeps, CSV files, plots and docs/figures.md.

    bench/figures/figures.py [--quick] [--out DIR] [--quasar BIN] [--only SWEEP ...]
                             [--cap-seconds S] [--cap-mb MB] [--plot-only]

Every point runs `quasar solve --json` (or `quasar generate`, `ltlf_bench`) in its own
process with a CPU-time cap and a resident-memory cap; a point over a cap is recorded as
such ("timeout" / "memout") and the sweep goes on. CPU time and peak RSS come from the
kernel's accounting of the child (wait4), not from quasar's own report. One progress line
per point goes to stderr.

--quick runs a small subset (seconds, for CI) into a temporary folder unless --out is
given, and fails (exit 1) if any engine's value differs from the explicit oracle's on any
point. The full run writes docs/figures/*.csv, *.svg, *.png and docs/figures.md.

The plots refuse to draw a point whose engines disagree on the value: disagreement is an
error, not a data point.

run.json in the output folder records per sweep the date, commit, wall time and load of
the run that measured it; `--only` re-runs some sweeps and the page still shows every
sweep whose CSV is in the folder, with its provenance.

Beyond one process: the points are numbered in the order a serial run measures them;
`--shard I/N --out DIR` measures those whose number is I mod N (CSV files plus
shard.json), `--jobs-file F --shards N --out DIR` writes one such command per shard (run
them with GNU parallel, `parallel < F`, or a job array), and `--merge DIR... --out OUT`
writes the serial run's CSV files (rows in the serial order) from all the shards, then
plots and writes the page as a serial run does. Points measured in parallel on one
machine share its cores: their times are comparable only with care.
"""

import argparse
import csv
import json
import shlex
import os
import resource
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples" / "iros23"

# One colour and marker per engine, the same in every figure. Each label is a row of quasar's
# solver registry (`quasar solve --list-engines --json`, which gives the row's flags) plus
# the flags that are not a row (the symbolic transition relation).
ENGINES = {
    # label: (registry row, extra flags, colour, marker)
    # The oracle: value iteration on the materialized game and product (regret: the
    # reference pipeline, whose flags are the same).
    "explicit vi": ("explicit-vi", [], "#1f77b4", "o"),
    "explicit compact": ("explicit-compact", [], "#8c564b", "<"),
    "explicit dijkstra": ("explicit-dijkstra", [], "#17becf", "v"),
    "symbolic monolithic": ("symbolic-vi", ["--tr", "monolithic"], "#d62728", "s"),
    "symbolic partitioned": ("symbolic-vi", ["--tr", "partitioned"], "#ff7f0e", "D"),
    "symbolic cost-layered": ("symbolic-cost-layered", [], "#9467bd", "^"),
    "regret fast": ("regret-fast", [], "#2ca02c", "P"),
}
ORIGINAL_STYLE = ("#000000", "x")
ORIGINAL_LABEL = "original (Python + CUDD), same machine type"
ORACLE = "explicit vi"
# The CPU limit per formula and backend of the LTLf sweep whose CSV the cactus plot draws
# (`ltlf_bench --limit 10`, docs/benchmarks.md).
LTLF_LIMIT_S = 10

MINMAX_ENGINES = ["explicit vi", "explicit compact", "explicit dijkstra", "symbolic monolithic",
                  "symbolic partitioned", "symbolic cost-layered"]
REGRET_ENGINES = ["explicit vi", "regret fast", "symbolic monolithic", "symbolic partitioned"]

# The original tool's measurements on this machine type (user CPU s, peak RSS MB); None =
# no result within the run's cap (at least 30 minutes).
ORIGINAL = {
    "regret_boxes": {2: (3.5, 164), 3: (106, 900), 4: (755, 1800), 5: None, 6: None},
    "regret_locs_b30": {7: (33, 500), 9: (201, 1100), 10: (550, 1900), 11: None, 12: None},
    "minmax_locs": {15: (600, 1700), 17: None, 20: None, 24: None},
    "regret_budget": {24: (13, None), 36: (52, None), 48: (136, None)},
}

# IROS'23 files: (file, number of locations |L|, number of boxes |O|).
VARYING_LOCS = [("p00", 7), ("p01", 8), ("p02", 9), ("p03", 10), ("p04", 11), ("p05", 12),
                ("p06", 15), ("p07", 17), ("p08", 20), ("p09", 24)]
VARYING_BOXES = [("p00", 2), ("p01", 3), ("p02", 4), ("p03", 5), ("p04", 6)]


class Point:
    """One measured run: which sweep, which x, which engine, and what came back."""

    FIELDS = ["sweep", "name", "x", "engine", "status", "cpu_s", "rss_mb", "value",
              "min_budget", "budget", "product_states", "gu_states", "gbr_states",
              "peak_nodes", "message"]

    def __init__(self, **kw):
        for f in self.FIELDS:
            setattr(self, f, kw.get(f, ""))

    def row(self):
        return {f: getattr(self, f) for f in self.FIELDS}


def run_capped(cmd, cap_s, cap_mb, cwd=None):
    """Runs cmd with a CPU cap (RLIMIT_CPU) and an RSS cap (polled from /proc).

    Returns (status, cpu_s, rss_mb, stdout, stderr, exit code); status is "ok" (exit 0),
    "lost" (exit 2: no winning strategy), "timeout", "memout" or "error"."""
    def limits():
        os.setpgrp()
        resource.setrlimit(resource.RLIMIT_CPU, (int(cap_s) + 1, int(cap_s) + 2))

    out_f = tempfile.TemporaryFile()
    err_f = tempfile.TemporaryFile()
    proc = subprocess.Popen(cmd, stdout=out_f, stderr=err_f, cwd=cwd, preexec_fn=limits)
    memout = False
    # CPU is the cap; the wall clock only catches a hang (generous: on a shared machine a
    # point's wall time can be several times its CPU time).
    wall_cap = 10 * cap_s + 60
    wall_killed = False
    start = time.monotonic()
    status_path = f"/proc/{proc.pid}/status"
    while True:
        pid, wstatus, ru = os.wait4(proc.pid, os.WNOHANG)
        if pid == proc.pid:
            break
        try:
            with open(status_path) as f:
                for line in f:
                    if line.startswith("VmRSS:"):
                        if int(line.split()[1]) / 1024 > cap_mb:
                            memout = True
                            os.killpg(proc.pid, signal.SIGKILL)
                        break
        except OSError:
            pass
        if time.monotonic() - start > wall_cap and not wall_killed:
            wall_killed = True
            os.killpg(proc.pid, signal.SIGKILL)
        time.sleep(0.05)
    proc.returncode = os.waitstatus_to_exitcode(wstatus)
    cpu = ru.ru_utime + ru.ru_stime
    rss = ru.ru_maxrss / 1024.0
    out_f.seek(0)
    err_f.seek(0)
    out = out_f.read().decode(errors="replace")
    err = err_f.read().decode(errors="replace")
    code = proc.returncode
    if memout or "memory limit" in err:
        status = "memout"
    elif wall_killed and cpu < cap_s:
        status, err = "error", f"killed after {wall_cap:.0f} s of wall time (a hang?)\n" + err
    elif code == -signal.SIGXCPU or code == -signal.SIGKILL or cpu >= cap_s or \
            "time limit" in err:
        status = "timeout"
    elif code == 0:
        status = "ok"
    elif code == 2:
        status = "lost"
    else:
        status = "error"
    return status, cpu, rss, out, err, code


def progress(msg):
    print(f"[figures {time.strftime('%H:%M:%S')}] {msg}", file=sys.stderr, flush=True)


def engine_flags(quasar):
    """label -> the `quasar solve` flags of its registry row (plus its extra flags)."""
    out = subprocess.run([quasar, "solve", "--list-engines", "--json"], capture_output=True,
                         text=True, check=True).stdout
    table = json.loads(out)
    if table.get("format") != "quasar-engines/1":
        raise SystemExit(f"figures: {quasar} --list-engines: unknown format {table.get('format')}")
    rows = {row["name"]: row for row in table["engines"]}
    flags = {}
    for label, (row, extra, _, _) in ENGINES.items():
        if row not in rows:
            raise SystemExit(f"figures: {quasar} has no solver '{row}' (for '{label}')")
        flags[label] = [*rows[row]["flags"], *extra]
    return flags


def parse_shard(text):
    """ "I/N" with 0 <= I < N, as (I, N)."""
    try:
        i, n = (int(v) for v in text.split("/"))
    except ValueError:
        raise SystemExit(f"figures: --shard {text!r}: expected I/N, e.g. 0/4")
    if not 0 <= i < n:
        raise SystemExit(f"figures: --shard {text!r}: expected I/N with 0 <= I < N")
    return i, n


class Runner:
    """Runs the points of the sweeps in order; with a shard (I, N) only those whose running
    index is I mod N (the others are None), each point remembering its index."""

    def __init__(self, args):
        self.quasar = args.quasar
        self.cap_s = args.cap_seconds
        self.cap_mb = args.cap_mb
        self.work = Path(tempfile.mkdtemp(prefix="quasar-figures-"))
        self.flags = engine_flags(self.quasar)
        self.shard = parse_shard(args.shard) if getattr(args, "shard", None) else None
        self.count = 0

    def solve(self, sweep, name, x, engine, scenario_args, extra=()):
        index, self.count = self.count, self.count + 1
        if self.shard and index % self.shard[1] != self.shard[0]:
            return None
        p = self.measure(sweep, name, x, engine, scenario_args, extra)
        p.index = index
        return p

    def measure(self, sweep, name, x, engine, scenario_args, extra=()):
        cmd = [self.quasar, "solve", *scenario_args, *self.flags[engine], *extra, "--json"]
        status, cpu, rss, out, err, code = run_capped(cmd, self.cap_s, self.cap_mb)
        p = Point(sweep=sweep, name=name, x=x, engine=engine, status=status,
                  cpu_s=f"{cpu:.3f}", rss_mb=f"{rss:.1f}")
        if status in ("ok", "lost"):
            try:
                j = json.loads(out.strip().splitlines()[-1])
            except (ValueError, IndexError):
                p.status, p.message = "error", "unreadable --json output"
                j = None
            if j is not None:
                p.value = "" if j.get("value") is None else j["value"]
                p.min_budget = j.get("min_budget", "") or ""
                p.budget = j.get("budget", "") or ""
                # Min-max results have `product`; regret results count the product in
                # their engine statistics (the regret games are built by the engine).
                p.product_states = ((j.get("product") or {}).get("states")
                                    or (j.get("stats") or {}).get("product_states", "") or "")
                p.gu_states = (j.get("graph_of_utility") or {}).get("states", "") or ""
                p.gbr_states = (j.get("graph_of_best_response") or {}).get("states", "") or ""
                p.peak_nodes = (j.get("stats") or {}).get("peak_nodes", "") or ""
        elif status == "error":
            p.message = (err.strip().splitlines() or [f"exit {code}"])[-1][:200]
        progress(f"{sweep} {name} [{engine}]: {p.status} {cpu:.2f}s CPU {rss:.0f} MB"
                 + (f" value {p.value}" if p.value != "" else "")
                 + (f" ({p.message})" if p.message else ""))
        return p

    def generate(self, boxes, robot_locs, human_locs, seed=1):
        """A world from `quasar generate`; returns its scenario file."""
        out = self.work / f"gen-o{boxes}-r{robot_locs}-h{human_locs}-s{seed}"
        if not (out / "scenario.json").exists():
            cmd = [self.quasar, "generate", "--boxes", str(boxes), "--robot-locations",
                   str(robot_locs), "--human-locations", str(human_locs), "--seed", str(seed),
                   "--out", str(out)]
            r = subprocess.run(cmd, capture_output=True, text=True)
            if r.returncode != 0:
                raise SystemExit(f"figures: {' '.join(cmd)} failed: {r.stderr.strip()}")
        return out / "scenario.json"


def sweep_minmax_locs(r, quick):
    """Fig. 4 (left): |O| = 3, growing |L| (IROS'23 varying_locs, then generated)."""
    pts = []
    files = VARYING_LOCS[:3] if quick else VARYING_LOCS
    for f, locs in files:
        sc = str(EXAMPLES / "varying_locs" / f"{f}.json")
        for e in MINMAX_ENGINES:
            pts.append(r.solve("minmax_locs", f"varying_locs/{f}", locs, e, [sc]))
    if not quick:
        for human in (24, 28):
            sc = str(r.generate(3, 4, human))
            for e in MINMAX_ENGINES:
                pts.append(r.solve("minmax_locs", f"generated 3x(4+{human})", 4 + human, e,
                                   [sc]))
    return pts


def sweep_minmax_boxes(r, quick):
    """Fig. 4 (right): |L| = 8, 2..6 boxes (varying_boxes), then generated beyond."""
    pts = []
    files = VARYING_BOXES[:2] if quick else VARYING_BOXES
    for f, boxes in files:
        sc = str(EXAMPLES / "varying_boxes" / f"{f}.json")
        for e in MINMAX_ENGINES:
            pts.append(r.solve("minmax_boxes", f"varying_boxes/{f}", boxes, e, [sc]))
    if not quick:
        # |L| = 8 as in varying_boxes (4 + 4); a generated task moves every box to a goal.
        for boxes in (7,):
            sc = str(r.generate(boxes, 4, 4))
            for e in MINMAX_ENGINES:
                pts.append(r.solve("minmax_boxes", f"generated {boxes}x(4+4)", boxes, e, [sc]))
    return pts


def sweep_regret_budget(r, quick):
    """Fig. 5 (left): |O| = 3, |L| = 7 (varying_locs/p00), B from the min budget to 80."""
    pts = []
    sc = str(EXAMPLES / "varying_locs" / "p00.json")
    budgets = [24, 30, 36] if quick else [24, 30, 36, 42, 48, 56, 64, 72, 80]
    for b in budgets:
        for e in REGRET_ENGINES:
            pts.append(r.solve("regret_budget", f"varying_locs/p00 B={b}", b, e,
                               [sc, "--objective", "regret", "--budget", str(b)]))
    return pts


def sweep_regret_locs(r, quick):
    """Fig. 5 (middle): |O| = 3, B = 25, |L| growing to 20."""
    pts = []
    files = [f for f in VARYING_LOCS if f[1] <= 20]
    for f, locs in (files[:2] if quick else files):
        sc = str(EXAMPLES / "varying_locs" / f"{f}.json")
        for e in REGRET_ENGINES:
            pts.append(r.solve("regret_locs", f"varying_locs/{f} B=25", locs, e,
                               [sc, "--objective", "regret", "--budget", "25"]))
    return pts


def sweep_regret_boxes(r, quick):
    """Fig. 5 (right): |L| = 8, |O| = 2..6, B = 1.25 x min budget."""
    pts = []
    for f, boxes in (VARYING_BOXES[:2] if quick else VARYING_BOXES):
        sc = str(EXAMPLES / "varying_boxes" / f"{f}.json")
        for e in REGRET_ENGINES:
            pts.append(r.solve("regret_boxes", f"varying_boxes/{f}", boxes, e,
                               [sc, "--objective", "regret", "--reg-factor", "1.25"]))
    return pts


SWEEPS = {
    "minmax_locs": (sweep_minmax_locs, "number of locations |L| (|O| = 3)",
                    "Min-max, growing number of locations"),
    "minmax_boxes": (sweep_minmax_boxes, "number of boxes |O| (|L| = 8)",
                     "Min-max, growing number of boxes"),
    "regret_budget": (sweep_regret_budget, "budget B (|O| = 3, |L| = 7)",
                      "Regret, growing budget"),
    "regret_locs": (sweep_regret_locs, "number of locations |L| (|O| = 3, B = 25)",
                    "Regret, growing number of locations"),
    "regret_boxes": (sweep_regret_boxes, "number of boxes |O| (|L| = 8, B = 1.25 x min budget)",
                     "Regret, growing number of boxes"),
}


def disagreements(points):
    """Points whose solved engines do not all report the oracle's value."""
    by_name = {}
    for p in points:
        if p.status in ("ok", "lost"):
            by_name.setdefault((p.sweep, p.name), []).append(p)
    bad = []
    for key, ps in by_name.items():
        values = {str(p.value) for p in ps}
        if len(values) > 1:
            bad.append((key, {p.engine: p.value for p in ps}))
    return bad


def oracle_missing(points):
    """Points the oracle did not solve while another engine did (nothing to compare with)."""
    solved = {(p.sweep, p.name) for p in points if p.engine == ORACLE and p.status in ("ok", "lost")}
    return sorted({(p.sweep, p.name) for p in points
                   if p.status in ("ok", "lost") and (p.sweep, p.name) not in solved})


def write_csv(path, points):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=Point.FIELDS)
        w.writeheader()
        for p in points:
            w.writerow(p.row())


def read_csv(path):
    with open(path, newline="") as f:
        return [Point(**row) for row in csv.DictReader(f)]


def plot_sweep(out_dir, sweep, points, xlabel, title):
    """Time and memory against x, one series per engine plus the original tool."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    bad = disagreements(points)
    if bad:
        raise SystemExit(f"figures: refusing to plot {sweep}: engines disagree: {bad}")
    fig, (ax_t, ax_m) = plt.subplots(1, 2, figsize=(11, 4.9))
    engines = [e for e in ENGINES if any(p.engine == e for p in points)]
    for e in engines:
        colour, marker = ENGINES[e][2], ENGINES[e][3]
        ok = sorted((float(p.x), float(p.cpu_s), float(p.rss_mb)) for p in points
                    if p.engine == e and p.status in ("ok", "lost"))
        capped = sorted(float(p.x) for p in points
                        if p.engine == e and p.status in ("timeout", "memout"))
        if ok:
            ax_t.plot([o[0] for o in ok], [max(o[1], 1e-3) for o in ok], marker=marker,
                      color=colour, label=e)
            ax_m.plot([o[0] for o in ok], [o[2] for o in ok], marker=marker, color=colour,
                      label=e)
        if capped:
            cap = max([float(p.cpu_s) for p in points] + [1])
            ax_t.scatter(capped, [cap] * len(capped), marker="x", color=colour, s=60)
    orig = ORIGINAL.get(sweep, {})
    if sweep == "regret_locs":  # the original ran at B = 1.25 x min budget = 30, not 25
        orig = ORIGINAL["regret_locs_b30"]
    if orig:
        xs = sorted(orig)
        done = [(x, orig[x]) for x in xs if orig[x] is not None]
        none = [x for x in xs if orig[x] is None]
        label = ORIGINAL_LABEL + (" (B = 30)" if sweep == "regret_locs" else "")
        if done:
            ax_t.plot([d[0] for d in done], [d[1][0] for d in done], linestyle="--",
                      marker=ORIGINAL_STYLE[1], color=ORIGINAL_STYLE[0], label=label)
            mem = [(d[0], d[1][1]) for d in done if d[1][1] is not None]
            if mem:
                ax_m.plot([m[0] for m in mem], [m[1] for m in mem], linestyle="--",
                          marker=ORIGINAL_STYLE[1], color=ORIGINAL_STYLE[0], label=label)
        if none:
            ax_t.scatter(none, [1800] * len(none), marker=7, color=ORIGINAL_STYLE[0], s=80,
                         label="original: no result within its cap (≥ 30 min)")
    ax_t.set_yscale("log")
    ax_t.set_ylabel("CPU time of the whole pipeline (s, log)")
    ax_m.set_ylabel("peak resident memory (MB)")
    ax_m.set_yscale("log")
    for ax in (ax_t, ax_m):
        ax.set_xlabel(xlabel)
        ax.grid(True, which="both", alpha=0.3)
    # One legend under both panels: inside a panel it hid the original tool's markers.
    handles, labels = ax_t.get_legend_handles_labels()
    fig.suptitle(title + "  (x on the time axis: over the cap)")
    fig.tight_layout(rect=(0, 0.14, 1, 1))
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=8, frameon=False)
    for ext in ("svg", "png"):
        fig.savefig(out_dir / f"{sweep}.{ext}", dpi=110)
    plt.close(fig)


def ltlf_cactus(out_dir, csv_path):
    """Cactus plot: formulas solved (sorted) against time per formula, native vs MONA."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # ltlf_bench --csv: one row per formula and backend (file, backend, status, cpu_s, ...);
    # status ok / timeout / memory / failed. Only ok runs are points; the others are counted.
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    files = {r["file"] for r in rows}
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    counts = {}
    for backend, colour in (("native", "#2ca02c"), ("mona", "#8c564b")):
        mine = [r for r in rows if r["backend"] == backend]
        times = sorted(float(r["cpu_s"]) for r in mine if r["status"] == "ok")
        counts[backend] = {s: sum(1 for r in mine if r["status"] == s)
                           for s in sorted({r["status"] for r in mine})}
        others = ", ".join(f"{k} {v}" for k, v in counts[backend].items() if k != "ok")
        ax.plot(range(1, len(times) + 1), times, color=colour,
                label=f"{backend}: {len(times)} ok" + (f"; {others}" if others else ""))
    ax.set_yscale("log")
    ax.set_xlabel(f"formulas translated (of {len(files)})")
    ax.set_ylabel("CPU time per formula (s, log)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    ax.set_title("LTLf → minimal DFA: native vs MONA")
    fig.tight_layout()
    for ext in ("svg", "png"):
        fig.savefig(out_dir / f"ltlf_cactus.{ext}", dpi=110)
    plt.close(fig)
    ok = {b: {r["file"]: r["states"] for r in rows if r["backend"] == b and r["status"] == "ok"}
          for b in ("native", "mona")}
    both = ok["native"].keys() & ok["mona"].keys()
    return {"counts": counts, "files": len(files), "both": len(both),
            "native_only": len(ok["native"].keys() - both),
            "mona_only": len(ok["mona"].keys() - both),
            "states_differ": sum(1 for f in both if ok["native"][f] != ok["mona"][f]),
            "cpu_s": sum(float(r["cpu_s"]) for r in rows)}


def is_symbolic(engine):
    return engine.startswith("symbolic")


def is_explicit(engine):
    """quasar's explicit engines: the stored-graph and compact stores, Dijkstra, regret fast."""
    return engine.startswith("explicit") or engine == "regret fast"


def fastest_by_x(points, engine_filter):
    """x -> the least CPU time among the finished points of the engines engine_filter keeps."""
    by_x = {}
    for p in points:
        if p.status in ("ok", "lost") and engine_filter(p.engine):
            x = float(p.x)
            by_x[x] = min(by_x.get(x, 1e18), float(p.cpu_s))
    return by_x


def claims(points):
    """The paper's two claims on these points, counted per point (sweep, name, x):
    (symbolic wins over the fastest explicit engine, points both finished, symbolic wins
    over the explicit oracle, points both finished) and (monolithic wins over partitioned,
    points both finished, median partitioned / monolithic CPU ratio)."""
    sym_wins = shared = 0
    oracle_wins = oracle_shared = 0
    mono_wins = both = 0
    ratios = []
    for sweep in sorted({p.sweep for p in points}):
        pts = [p for p in points if p.sweep == sweep]
        names = sorted({p.name for p in pts})
        for n in names:
            here = [p for p in pts if p.name == n]
            sym = fastest_by_x(here, is_symbolic)
            exp = fastest_by_x(here, is_explicit)
            oracle = fastest_by_x(here, lambda e: e == ORACLE)
            for x in sym:
                if x in exp:
                    shared += 1
                    sym_wins += sym[x] < exp[x]
                if x in oracle:
                    oracle_shared += 1
                    oracle_wins += sym[x] < oracle[x]
            mono = fastest_by_x(here, lambda e: e == "symbolic monolithic")
            part = fastest_by_x(here, lambda e: e == "symbolic partitioned")
            for x in mono:
                if x in part:
                    both += 1
                    mono_wins += mono[x] < part[x]
                    ratios.append(part[x] / max(mono[x], 1e-3))
    ratios.sort()
    median = ratios[len(ratios) // 2] if ratios else None
    return (sym_wins, shared, oracle_wins, oracle_shared), (mono_wins, both, median)


def times_faster(ratios):
    if len(ratios) == 1:
        return f"{ratios[0]:.0f}x faster on the one point where it finished"
    return f"{min(ratios):.0f}x to {max(ratios):.0f}x faster where it finished"


def reading(sweep, points):
    """Two lines of reading for a figure, computed from its points."""
    sym = fastest_by_x(points, is_symbolic)
    exp = fastest_by_x(points, is_explicit)
    allb = fastest_by_x(points, lambda e: True)
    xs = sorted(allb)
    if not xs:
        return "No point finished."
    last = xs[-1]
    fastest = min((p for p in points if float(p.x) == last and p.status in ("ok", "lost")),
                  key=lambda p: float(p.cpu_s)).engine
    lines = [f"Largest point: x = {last:g}, fastest engine {fastest} ({allb[last]:.2f} s CPU)."]
    common = [x for x in xs if x in sym and x in exp]
    if common:
        wins = [x for x in common if sym[x] < exp[x]]
        lines.append(f"Symbolic beats the fastest explicit engine on {len(wins)} of "
                     f"{len(common)} points where both finished"
                     + (f" (x = {', '.join(f'{x:g}' for x in wins)})" if wins else "")
                     + f"; at x = {common[-1]:g}: symbolic {sym[common[-1]]:.2f} s, "
                     f"explicit {exp[common[-1]]:.2f} s.")
    _, (mono_wins, both, median) = claims(points)
    if both:
        lines.append(f"Monolithic is faster than partitioned on {mono_wins} of {both} points"
                     f" (median partitioned / monolithic CPU: {median:.2f}).")
    orig = ORIGINAL.get("regret_locs_b30" if sweep == "regret_locs" else sweep, {})
    ratios = sorted(orig[x][0] / allb[float(x)] for x in orig
                    if orig[x] is not None and float(x) in allb and allb[float(x)] > 0)
    if ratios:
        lines.append("Against the original tool"
                     + (" (its runs used B = 30 = 1.25 x min budget)" if sweep == "regret_locs"
                        else "") + ": " + times_faster(ratios) + ".")
    return " ".join(lines)


def write_page(out_dir, page, sweeps_done, points, ltlf_summary, quick, elapsed, info):
    rel = os.path.relpath(out_dir, page.parent)
    with open(page, "w") as f:
        f.write("# quasar — the paper's experiments\n\n")
        f.write("Made by `make figures` (`bench/figures/figures.py`); every point ran in its own "
                "process under a CPU-time and memory cap, and a point over a cap is drawn as a "
                "cross, not dropped. CPU time and peak memory are the kernel's accounting of "
                "that process. The dashed black series is the original tool (Python + CUDD) "
                "measured on the same machine type; a black triangle marks an instance on "
                "which it gave no result within its cap. The plots refuse to draw a point "
                "whose engines disagree on the value. Product sizes in the CSV files are as "
                "each engine counts them: the explicit value-iteration stores solve the "
                "reference's product domain (every reachable game state × every DFA state), "
                "Dijkstra and the symbolic engines the reachable product.\n\n")
        cpu = sum(float(p.cpu_s) for p in points)
        runs = info.get("sweeps", {})
        f.write(f"Measured in {elapsed / 60:.1f} min of wall time, {cpu / 60:.1f} min of CPU "
                f"time summed over its {len(points)} points"
                + (" (quick subset)" if quick else "") + ". ")
        for date, commit in sorted({(v.get("date"), v.get("commit")) for v in runs.values()},
                                   key=str):
            names = [f"{s} (load average {v['load_average_at_end']} at its end)"
                     if v.get("load_average_at_end") is not None else s
                     for s, v in runs.items() if (v.get("date"), v.get("commit")) == (date, commit)]
            f.write(f"Quasar at commit `{commit}` on {date}: " + ", ".join(names) + ". ")
        f.write("CPU times, not wall times, are the measure on a shared machine.\n\n")
        (sym_wins, shared, oracle_wins, oracle_shared), (mono_wins, both, median) = \
            claims(points)
        if shared or both:
            f.write("## The paper's claims on these points\n\n")
            if shared:
                f.write(f"- Symbolic vs explicit: the fastest symbolic engine beats explicit "
                        f"value iteration on the stored graph (`{ORACLE}`, the explicit "
                        f"approach the paper compares with) on {oracle_wins} of the "
                        f"{oracle_shared} points where both finished, and the fastest explicit "
                        f"engine of quasar (compact store, Dijkstra, regret fast) on {sym_wins} "
                        f"of {shared}.\n")
            if both:
                f.write(f"- Monolithic vs partitioned: monolithic is faster on {mono_wins} of "
                        f"the {both} points where both finished; median partitioned / "
                        f"monolithic CPU ratio {median:.2f}.\n")
            f.write("\n")
        for s in sweeps_done:
            _, xlabel, title = SWEEPS[s]
            pts = [p for p in points if p.sweep == s]
            f.write(f"## {title}\n\n![{title}]({rel}/{s}.svg)\n\n")
            f.write(reading(s, pts) + f" Data: `{rel}/{s}.csv`.\n\n")
        if ltlf_summary is not None:
            f.write("## LTLf translation: native vs MONA\n\n")
            f.write(f"![LTLf cactus]({rel}/ltlf_cactus.svg)\n\n")
            f.write(ltlf_reading(ltlf_summary) + f" Data: `{rel}/ltlf.csv` (made by "
                    "`ltlf_bench`; how and how long: `docs/benchmarks.md`, \"LTLf → DFA "
                    "translation\").\n\n")


def ltlf_reading(summary):
    """What the cactus plot says, in words: outcomes per backend and the overlap."""
    counts = summary["counts"]
    text = "Outcomes per backend: " + "; ".join(
        f"{b}: " + ", ".join(f"{k} {v}" for k, v in sorted(c.items()))
        for b, c in counts.items()) + "."
    text += (f" Of {summary['files']} formulas, both finished {summary['both']}, native only "
             f"{summary['native_only']}, MONA only {summary['mona_only']}; the minimal DFAs' "
             f"state counts differ on {summary['states_differ']} of the formulas both "
             f"finished. CPU time of the sweep: {summary['cpu_s'] / 3600:.1f} h "
             f"(limit {LTLF_LIMIT_S} s of CPU per formula and backend).")
    return text


def write_jobs(args):
    """One command line per shard: the same options with --shard I/N --out DIR/shard-I-of-N."""
    if not args.shards or args.shards < 1 or not args.out:
        raise SystemExit("figures: --jobs-file needs --shards N (N >= 1) and --out DIR")
    argv = [a for a in sys.argv[1:]]
    for opt in ("--jobs-file", "--shards", "--out"):
        while opt in argv:
            i = argv.index(opt)
            del argv[i:i + 2]
        argv = [a for a in argv if not a.startswith(opt + "=")]
    out = Path(args.out).resolve()
    lines = []
    for i in range(args.shards):
        cmd = [sys.executable, str(Path(__file__).resolve()), *argv, "--shard",
               f"{i}/{args.shards}", "--out", str(out / f"shard-{i}-of-{args.shards}")]
        lines.append(f"cd {shlex.quote(str(Path.cwd()))} && " + " ".join(map(shlex.quote, cmd)))
    Path(args.jobs_file).write_text("\n".join(lines) + "\n")
    progress(f"wrote {args.shards} jobs to {args.jobs_file}; run them (e.g. `parallel < "
             f"{args.jobs_file}`), then: figures.py --merge {out}/shard-*-of-{args.shards} "
             f"--out DIR")
    return 0


def run_shard(args):
    """Measures this shard's points into --out: one CSV per sweep and shard.json (the
    shard, the number of points of the whole run, each CSV row's index)."""
    if not args.out:
        raise SystemExit("figures: --shard needs --out DIR")
    out_dir = Path(args.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    r = Runner(args)
    order, wall = {}, {}
    commit = subprocess.run(["git", "-C", str(ROOT), "describe", "--always", "--dirty"],
                            capture_output=True, text=True).stdout.strip() or "unknown"
    for s in args.only or list(SWEEPS):
        t0 = time.monotonic()
        pts = [p for p in SWEEPS[s][0](r, args.quick) if p]
        write_csv(out_dir / f"{s}.csv", pts)
        order[s] = [p.index for p in pts]
        wall[s] = round(time.monotonic() - t0, 1)
    i, n = r.shard
    (out_dir / "shard.json").write_text(json.dumps(
        {"shard": i, "shards": n, "points": r.count, "quick": args.quick, "order": order,
         "wall_s": wall, "commit": commit, "date": time.strftime("%Y-%m-%d")},
        indent=1) + "\n")
    return 0


def merge_shards(args):
    """Writes the serial run's CSV files into --out from every shard of one run."""
    if not args.out:
        raise SystemExit("figures: --merge needs --out DIR")
    rows, seen, total, count = {}, {}, None, None
    for d in map(Path, args.merge):
        try:
            info = json.loads((d / "shard.json").read_text())
        except (OSError, ValueError) as e:
            raise SystemExit(f"figures: {d}: not a shard folder ({e})")
        if total is not None and (info["points"], info["shards"]) != (total, count):
            raise SystemExit(f"figures: {d}: a shard of another run")
        total, count = info["points"], info["shards"]
        if info["shard"] in seen:
            raise SystemExit(f"figures: {d}: shard {info['shard']}/{count} also in "
                             f"{seen[info['shard']]}")
        seen[info["shard"]] = d
        for s, indices in info["order"].items():
            for index, p in zip(indices, read_csv(d / f"{s}.csv")):
                rows.setdefault(s, []).append((index, p))
    missing = sorted(set(range(count)) - set(seen))
    if missing:
        raise SystemExit(f"figures: --merge: shard {missing[0]}/{count} is missing")
    got = sorted(i for pts in rows.values() for i, _ in pts)
    if got != list(range(total)):
        raise SystemExit("figures: --merge: the shards do not hold every point once")
    out_dir = Path(args.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    for s, pts in rows.items():
        write_csv(out_dir / f"{s}.csv", [p for _, p in sorted(pts, key=lambda t: t[0])])
    # Provenance as a serial run records it; wall_s is the sum over the shards.
    infos = [json.loads((d / "shard.json").read_text()) for d in map(Path, args.merge)]
    runs = {s: {"wall_s": round(sum(i["wall_s"].get(s, 0) for i in infos), 1),
                "date": infos[0]["date"], "commit": infos[0]["commit"],
                "load_average_at_end": None, "shards": count} for s in rows}
    (out_dir / "run.json").write_text(json.dumps({"sweeps": runs}, indent=1, sort_keys=True)
                                      + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="small subset for CI (≤ 2 minutes)")
    ap.add_argument("--out", help="output folder (default docs/figures; --quick: a temp dir)")
    ap.add_argument("--page", help="figures page (default docs/figures.md with the full run)")
    ap.add_argument("--quasar", default=str(ROOT / "build" / "quasar"))
    ap.add_argument("--only", nargs="*", choices=list(SWEEPS), help="run only these sweeps")
    ap.add_argument("--cap-seconds", type=float, default=60.0, help="CPU cap per point")
    ap.add_argument("--cap-mb", type=float, default=4096.0, help="RSS cap per point (MB)")
    ap.add_argument("--ltlf-csv", help="ltlf_bench --csv output to draw the cactus plot from")
    ap.add_argument("--plot-only", action="store_true", help="redraw from the CSV files")
    ap.add_argument("--shard", help="run only shard I/N of the points (0 <= I < N) into --out "
                    "(CSV files and shard.json; no plots), for --merge")
    ap.add_argument("--jobs-file", help="write one command per shard to this file (with "
                    "--shards N and --out DIR: shard I goes to DIR/shard-I-of-N)")
    ap.add_argument("--shards", type=int, help="number of shards for --jobs-file")
    ap.add_argument("--merge", nargs="+", metavar="DIR",
                    help="merge these shard folders (every shard of one run) into --out, then "
                    "plot and write the page as a serial run does")
    args = ap.parse_args()
    if args.jobs_file:
        return write_jobs(args)
    if args.shard:
        return run_shard(args)
    if args.merge:
        merge_shards(args)
        args.plot_only = True

    if args.out:
        out_dir = Path(args.out)
    elif args.quick:
        out_dir = Path(tempfile.mkdtemp(prefix="quasar-figures-quick-"))
    else:
        out_dir = ROOT / "docs" / "figures"
    out_dir.mkdir(parents=True, exist_ok=True)
    sweeps = args.only or list(SWEEPS)
    start = time.monotonic()
    # Before any output is written: the run's own files must not make the tree "dirty".
    commit = subprocess.run(["git", "-C", str(ROOT), "describe", "--always", "--dirty"],
                            capture_output=True, text=True).stdout.strip() or "unknown"
    # run.json: when and by which commit each sweep was measured, so that re-running some
    # sweeps (--only) keeps the others' points and says where each came from.
    run_info = out_dir / "run.json"
    runs = {}
    if run_info.exists() and not args.quick:
        runs = json.loads(run_info.read_text()).get("sweeps", {})
    if not args.plot_only:
        r = Runner(args)
        for s in sweeps:
            t0 = time.monotonic()
            write_csv(out_dir / f"{s}.csv", [p for p in SWEEPS[s][0](r, args.quick) if p])
            runs[s] = {"wall_s": round(time.monotonic() - t0, 1),
                       "date": time.strftime("%Y-%m-%d"), "commit": commit,
                       "load_average_at_end": round(os.getloadavg()[1], 1)}
    if not args.quick:
        # Every sweep measured so far in this folder: the page shows them all.
        sweeps = [s for s in SWEEPS if (out_dir / f"{s}.csv").exists()]
    points = [p for s in sweeps if (out_dir / f"{s}.csv").exists()
              for p in read_csv(out_dir / f"{s}.csv")]
    bad = disagreements(points)
    missing = oracle_missing(points)
    errors = [p for p in points if p.status == "error"]
    for key, vals in bad:
        print(f"figures: engines disagree on {key}: {vals}", file=sys.stderr)
    for e in errors:
        print(f"figures: {e.sweep} {e.name} [{e.engine}] failed: {e.message}", file=sys.stderr)
    if args.quick:
        for key in missing:
            print(f"figures: the oracle did not solve {key}", file=sys.stderr)
        ok = not bad and not errors and not missing
        print(f"figures quick: {len(points)} points, {len(bad)} disagreements, "
              f"{len(errors)} errors, {len(missing)} without oracle; output in {out_dir}")
        return 0 if ok else 1
    if bad:
        return 1
    done = [s for s in sweeps if any(p.sweep == s for p in points)]
    for s in done:
        _, xlabel, title = SWEEPS[s]
        plot_sweep(out_dir, s, [p for p in points if p.sweep == s], xlabel, title)
    ltlf_summary = None
    ltlf_csv = Path(args.ltlf_csv) if args.ltlf_csv else out_dir / "ltlf.csv"
    if ltlf_csv.exists():
        if ltlf_csv.resolve() != (out_dir / "ltlf.csv").resolve():
            (out_dir / "ltlf.csv").write_text(ltlf_csv.read_text())
        ltlf_summary = ltlf_cactus(out_dir, out_dir / "ltlf.csv")
    page = Path(args.page) if args.page else ROOT / "docs" / "figures.md"
    if not args.plot_only:
        run_info.write_text(json.dumps({"sweeps": runs}, indent=1, sort_keys=True) + "\n")
    info = {"sweeps": {s: v for s, v in runs.items() if s in done}}
    elapsed = sum(float(v.get("wall_s") or 0) for v in info["sweeps"].values())
    write_page(out_dir, page, done, points, ltlf_summary, args.quick, elapsed, info)
    progress(f"done in {(time.monotonic() - start) / 60:.1f} min: {out_dir}, {page}")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())

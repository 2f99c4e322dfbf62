"""Unit tests of bench/figures/figures.py: the caps, the refusal to plot disagreeing engines,
the claims it states, the LTLf summary and the per-sweep provenance (run.json).

    /usr/bin/python3 -m pytest bench/figures/test_figures.py
"""

import csv
import json
import subprocess
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import figures  # noqa: E402

SCRIPT = Path(__file__).resolve().parent / "figures.py"


def point(sweep="minmax_locs", name="p", x=7, engine="explicit vi", status="ok", cpu=1.0,
          value=24):
    return figures.Point(sweep=sweep, name=name, x=x, engine=engine, status=status,
                         cpu_s=str(cpu), rss_mb="10", value=value)


def test_run_capped_classifies_exit_codes_and_caps():
    py = sys.executable
    assert figures.run_capped([py, "-c", "pass"], 5, 512)[0] == "ok"
    assert figures.run_capped([py, "-c", "import sys; sys.exit(2)"], 5, 512)[0] == "lost"
    assert figures.run_capped([py, "-c", "import sys; sys.exit(1)"], 5, 512)[0] == "error"
    status, cpu, *_ = figures.run_capped([py, "-c", "while True: pass"], 1, 512)
    assert status == "timeout" and cpu >= 1.0
    hog = "b = bytearray(300 * 2**20); import time; time.sleep(5)"
    assert figures.run_capped([py, "-c", hog], 20, 100)[0] == "memout"


def test_disagreements_are_found_per_point():
    pts = [point(engine="explicit vi", value=24), point(engine="symbolic monolithic", value=24),
           point(name="q", engine="explicit vi", value=30),
           point(name="q", engine="symbolic monolithic", value=31),
           point(name="r", engine="symbolic monolithic", status="timeout", value="")]
    bad = figures.disagreements(pts)
    assert [key for key, _ in bad] == [("minmax_locs", "q")]


def test_claims_count_wins_and_median_ratio():
    pts = [point(name="a", x=1, engine="explicit vi", cpu=2.0),
           point(name="a", x=1, engine="explicit compact", cpu=0.5),
           point(name="a", x=1, engine="symbolic monolithic", cpu=1.0),
           point(name="a", x=1, engine="symbolic partitioned", cpu=3.0),
           point(name="b", x=2, engine="explicit vi", cpu=1.0),
           point(name="b", x=2, engine="symbolic monolithic", cpu=4.0),
           point(name="b", x=2, engine="symbolic partitioned", cpu=2.0)]
    (sym_wins, shared, oracle_wins, oracle_shared), (mono_wins, both, median) = \
        figures.claims(pts)
    # a: symbolic 1.0 beats vi 2.0 but not compact 0.5; b: symbolic 2.0 loses to vi 1.0.
    assert (sym_wins, shared, oracle_wins, oracle_shared) == (0, 2, 1, 2)
    # Ratios partitioned / monolithic: 3.0 and 0.5; the upper median is 3.0.
    assert (mono_wins, both, median) == (1, 2, 3.0)


def write_sweep(folder, sweep, points):
    figures.write_csv(folder / f"{sweep}.csv", points)


def test_plot_only_refuses_disagreeing_engines(tmp_path):
    write_sweep(tmp_path, "minmax_locs",
                [point(engine="explicit vi", value=24),
                 point(engine="symbolic monolithic", value=25)])
    r = subprocess.run([sys.executable, str(SCRIPT), "--plot-only", "--out", str(tmp_path),
                        "--page", str(tmp_path / "page.md")], capture_output=True, text=True)
    assert r.returncode == 1
    assert "engines disagree" in r.stderr
    assert not (tmp_path / "minmax_locs.svg").exists()
    assert not (tmp_path / "page.md").exists()


def test_page_keeps_every_sweep_with_its_commit(tmp_path):
    write_sweep(tmp_path, "minmax_locs", [point(), point(engine="symbolic monolithic")])
    write_sweep(tmp_path, "regret_budget",
                [point(sweep="regret_budget", x=24, value=0),
                 point(sweep="regret_budget", x=24, engine="regret fast", value=0)])
    runs = {"minmax_locs": {"wall_s": 60.0, "date": "2026-12-19", "commit": "aaaaaaa",
                            "load_average_at_end": None},
            "regret_budget": {"wall_s": 30.0, "date": "2026-12-19", "commit": "bbbbbbb",
                              "load_average_at_end": 2.0}}
    (tmp_path / "run.json").write_text(json.dumps({"sweeps": runs}))
    with open(tmp_path / "ltlf.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["file", "backend", "status", "cpu_s", "wall_s", "states", "max_rss_mb",
                    "reason"])
        w.writerows([["a", "native", "ok", "0.1", "0.1", "3", "5", ""],
                     ["a", "mona", "ok", "0.2", "0.2", "3", "5", ""],
                     ["b", "native", "ok", "0.1", "0.1", "7", "5", ""],
                     ["b", "mona", "failed", "1.0", "1.0", "", "5", "SIGABRT"],
                     ["c", "native", "timeout", "10.0", "10.0", "", "5", "CPU limit"],
                     ["c", "mona", "ok", "3.0", "3.0", "9", "5", ""]])
    r = subprocess.run([sys.executable, str(SCRIPT), "--plot-only", "--out", str(tmp_path),
                        "--page", str(tmp_path / "page.md")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    page = (tmp_path / "page.md").read_text()
    assert "Measured in 1.5 min of wall time" in page
    assert "commit `aaaaaaa` on 2026-12-19: minmax_locs." in page
    assert "commit `bbbbbbb` on 2026-12-19: regret_budget (load average 2.0 at its end)" in page
    assert "Of 3 formulas, both finished 1, native only 1, MONA only 1" in page
    assert "state counts differ on 0" in page
    for name in ("minmax_locs", "regret_budget", "ltlf_cactus"):
        assert (tmp_path / f"{name}.svg").exists() and (tmp_path / f"{name}.png").exists()


FAKE_QUASAR = """#!/usr/bin/env python3
import json, sys
args = sys.argv[1:]
if "--list-engines" in args:  # the solver table figures.py reads its engines' flags from
    rows = ["explicit-vi", "explicit-compact", "explicit-dijkstra", "symbolic-vi",
            "symbolic-cost-layered", "regret-fast"]
    print(json.dumps({"format": "quasar-engines/1",
                      "engines": [{"name": r, "flags": ["--solver", r]} for r in rows]}))
    sys.exit(0)
budget = int(args[args.index("--budget") + 1]) if "--budget" in args else 24
print(json.dumps({"value": budget // 6, "min_budget": 24, "budget": budget,
                  "product": {"states": 100 + budget}}))
"""


def fields(folder, sweep):
    """The CSV rows without the measured times and memory (which differ run to run)."""
    with open(folder / f"{sweep}.csv", newline="") as f:
        return [{k: v for k, v in row.items() if k not in ("cpu_s", "rss_mb")}
                for row in csv.DictReader(f)]


def test_shards_merge_to_the_serial_run(tmp_path):
    fake = tmp_path / "quasar"
    fake.write_text(FAKE_QUASAR)
    fake.chmod(0o755)
    base = [sys.executable, str(SCRIPT), "--quick", "--only", "regret_budget", "--quasar",
            str(fake)]
    serial = tmp_path / "serial"
    r = subprocess.run(base + ["--out", str(serial)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    jobs = tmp_path / "jobs.txt"
    r = subprocess.run(base + ["--jobs-file", str(jobs), "--shards", "3", "--out",
                               str(tmp_path / "sh")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = jobs.read_text().splitlines()
    assert len(lines) == 3 and "--shard 2/3" in lines[2]
    for line in reversed(lines):  # any order
        assert subprocess.run(line, shell=True, capture_output=True).returncode == 0, line
    merged = tmp_path / "merged"
    shards = [str(tmp_path / "sh" / f"shard-{i}-of-3") for i in range(3)]
    r = subprocess.run(base + ["--merge", *shards, "--out", str(merged)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    rows = fields(merged, "regret_budget")
    assert rows == fields(serial, "regret_budget")
    assert len(rows) == 3 * len(figures.REGRET_ENGINES)  # quick: three budgets
    assert [row["value"] for row in rows[:1]] == ["4"]  # B = 24 -> 24 // 6
    # A missing shard is refused, naming it.
    r = subprocess.run(base + ["--merge", *shards[:2], "--out", str(tmp_path / "bad")],
                       capture_output=True, text=True)
    assert r.returncode != 0 and "shard 2/3 is missing" in r.stderr


if __name__ == "__main__":
    sys.exit(pytest.main([__file__, "-q"]))

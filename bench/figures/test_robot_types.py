"""Unit tests of bench/figures/robot_types.py: the rows it reads from `solve --simulate`,
its refusal of malformed results, and a quick end-to-end run (simple_problem, 20 plays).

    /usr/bin/python3 -m pytest bench/figures/test_robot_types.py [--quasar build/quasar]
"""

import csv
import os
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import robot_types  # noqa: E402

QUASAR = os.environ.get("QUASAR_BINARY", str(robot_types.ROOT / "build" / "quasar"))


def sim(**over):
    humans = [{"human": h, "runs": 10, "successes": 10 if h != "adversarial" else 4,
               "mean_cost": 12.0} for h in robot_types.HUMANS]
    block = {"format": "quasar-simulation/1", "seed": 0, "humans": humans}
    block.update(over)
    return {"simulation": block}


def test_rows_per_human_type():
    rows = robot_types.rows_of("admissible", sim())
    assert [r["human"] for r in rows] == robot_types.HUMANS
    adv = rows[0]
    assert adv["success_rate"] == pytest.approx(0.4) and adv["mean_cost"] == 12.0


def test_malformed_results_are_refused():
    with pytest.raises(robot_types.FigureError):
        robot_types.rows_of("x", {})
    with pytest.raises(robot_types.FigureError):
        robot_types.rows_of("x", sim(humans=[]))
    bad = sim()
    bad["simulation"]["humans"][1]["successes"] = 11  # more successes than runs
    with pytest.raises(robot_types.FigureError):
        robot_types.rows_of("x", bad)


@pytest.mark.skipif(not Path(QUASAR).exists(), reason="no quasar binary")
def test_quick_run_writes_every_robot_and_human(tmp_path):
    assert robot_types.main(["--quick", "--quasar", QUASAR, "--out", str(tmp_path)]) == 0
    with open(tmp_path / "robot_types.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 16
    assert {r["robot"] for r in rows} == {"winning", "admissible", "best-effort", "regret"}
    # simple_problem can be forced: every robot finishes against every human, at cost 12
    # for the worst-case-optimal robots against the adversary.
    for r in rows:
        assert float(r["success_rate"]) == 1.0
    assert {float(r["mean_cost"]) for r in rows if r["human"] == "adversarial"
            and r["robot"] in ("winning", "admissible", "best-effort")} == {12.0}
    assert (tmp_path / "robot_types.svg").exists() and (tmp_path / "robot_types.png").exists()

"""quasar.solve: reference values (REFERENCE-SEMANTICS §8.1, ARIA LAB), the --json keys,
strategy queries, rollouts, errors with positions, timeout and the released GIL."""
import json
import pathlib
import threading

import pytest

import quasar
from conftest import SOURCE_DIR, cli_json, example, run_cli

DOMAIN = str(SOURCE_DIR / "domains" / "franka-hri.pddl")
GAMES_PROBLEM = example("tests/games/problem.pddl")


@pytest.mark.parametrize("name, value, iterations", [
    ("minmax-2", 9, 17),   # test_adversarial_game.py
    ("coop-2", 5, 13),     # test_cooperative_game.py
    ("minmax-1", None, 9),  # no winning strategy
])
def test_reference_vectors_8_1(name, value, iterations):
    r = quasar.solve(example(f"tests/games/{name}.json"))
    assert r.value == value
    assert r.iterations == iterations
    assert r.winning is (value is not None)


def test_world_and_task_as_arguments():
    # The §8.1 minmax-2 game given without its scenario file; aliases are a dict.
    r = quasar.solve(domain=DOMAIN, problem=GAMES_PROBLEM, task="F(p01 & XF(p17))",
                     aliases={"p01": "on(b0,l1)", "p17": "on(b1,l7)"}, weight=1)
    assert r.value == 9
    assert r.iterations == 17
    sym = quasar.solve(problem=GAMES_PROBLEM, task="F(p01 & XF(p17))", alias_pij=True,
                       weight=1, engine="symbolic", tr="monolithic", verify=True)
    assert (sym.value, sym.engine, sym.tr, sym.verified) == (9, "symbolic", "monolithic", True)


def test_aria_lab_with_the_gil_released():
    # While one thread solves ARIA LAB, another keeps running Python code: the solve does
    # not hold the GIL (with it held, the counter could not move until solve returned).
    ticks = [0]
    done = threading.Event()

    def spin():
        while not done.is_set():
            ticks[0] += 1

    results = {}

    def work():
        before = ticks[0]
        results["r"] = quasar.solve(example("aria-lab/scenario.json"), objective="minmax")
        results["during"] = ticks[0] - before

    spinner = threading.Thread(target=spin)
    spinner.start()
    worker = threading.Thread(target=work)
    worker.start()
    worker.join()
    done.set()
    spinner.join()
    r = results["r"]
    assert r.value == 28  # the ARIA LAB min budget (REFERENCE-SEMANTICS §8.3, f = 3)
    assert r.objective == "minmax" and r.algorithm == "dijkstra"
    assert results["during"] > 1000


def test_attributes_are_the_json_keys(minmax2):
    cli = cli_json("solve", example("tests/games/minmax-2.json"))
    assert set(minmax2.as_dict()) == set(cli)
    # The façade always builds the explicit game (its strategy queries need it); the CLI's
    # default compact store does not, so the game's edge count and the engine statistics
    # differ in what they report, not in the solution.
    for key in cli:
        if key not in ("time_s", "game", "stats"):
            assert getattr(minmax2, key) == cli[key], key
    assert minmax2.game["states"] == cli["game"]["states"]
    assert minmax2.format == "quasar-result/1"
    with pytest.raises(AttributeError):
        minmax2.no_such_key


def test_strategy_query_ints_are_range_checked(minmax2):
    # Out-of-range ints used to reach pybind11: "incompatible function arguments ... object
    # at 0x...". Now a ValueError naming the argument and its range.
    strategy = minmax2.strategy
    atoms = list(strategy)[0]["atoms"]
    for kw, bad in (("dfa", 2**40), ("k", -1), ("u", 2**70), ("b", -5)):
        with pytest.raises(ValueError, match=f"{kw} must be an integer from 0 to "):
            strategy.actions(atoms, **{kw: bad})
        with pytest.raises(ValueError, match=f"{kw} must be an integer from 0 to "):
            strategy.value(atoms, **{kw: bad})
    with pytest.raises(TypeError, match="u must be an integer, not float"):
        strategy.actions(atoms, u=1.5)
    with pytest.raises(ValueError, match="dfa must be an integer from 0 to 4294967295"):
        strategy.dfa_step(2**33, atoms)


def test_strategy_queries(minmax2):
    strategy = minmax2.strategy
    states = list(strategy)
    assert len(states) == len(strategy) > 1
    assert states[0]["value"] == 9
    for s in states:
        assert isinstance(s["atoms"], list)
        assert strategy.actions(s["atoms"], dfa=s["dfa"]) == s["optimal"]
        assert strategy.value(s["atoms"], dfa=s["dfa"]) == s["value"]
        if s["accepting"]:
            assert strategy.action(s["atoms"], dfa=s["dfa"]) is None
        else:
            assert strategy.action(s["atoms"], dfa=s["dfa"]) == s["optimal"][0]
        for succ in s["successors"]:
            nxt = states[succ["to"]]
            assert strategy.dfa_step(s["dfa"], nxt["atoms"]) == nxt["dfa"]
    # Aliases name atoms in queries too.
    first = states[0]["atoms"]
    assert strategy.actions(first) == states[0]["optimal"]
    with pytest.raises(quasar.InputError, match="on\\(b0,l99\\)"):
        strategy.actions(first + ["on(b0,l99)"])
    with pytest.raises(quasar.UsageError, match="two values"):
        strategy.actions(first + ["on(b0,l0)"])  # b0 is already somewhere else
    with pytest.raises(TypeError):
        strategy.actions("ready(l0)")


def test_rollouts_with_every_policy(minmax2):
    plays = minmax2.rollouts()
    assert set(plays) == set(quasar.POLICIES)
    for policy, play in plays.items():
        assert play["format"] == "quasar-rollout/1"
        assert play["policy"] == policy
        assert play["reached"], policy
        assert play["total_cost"] <= 9
        assert play["steps"][-1]["cost_so_far"] == play["total_cost"]
    # Against the worst human the min-max strategy spends exactly the min budget.
    assert plays["adversarial"]["total_cost"] == 9
    assert minmax2.rollout("random", seed=3) == minmax2.rollout("random", seed=3)
    with pytest.raises(quasar.UsageError):
        minmax2.rollout("friendly")


def test_formula_errors_carry_the_position():
    with pytest.raises(quasar.InputError) as e:
        quasar.solve(example("tests/games/minmax-2.json"), task="F(p01 &")
    assert (e.value.kind, e.value.file, e.value.line, e.value.column) == ("input", "<task>", 1, 8)
    assert str(e.value).startswith("<task>:1:8:")


def test_pddl_errors_carry_file_line_column(tmp_path):
    bad = tmp_path / "bad.pddl"
    bad.write_text("(define (problem p) (:domain dynamic_franka_box_world)\n"
                   "  (:objects l0 - box_loc)\n  (:init (ready l0)\n")
    with pytest.raises(quasar.InputError) as e:
        quasar.solve(problem=str(bad), task="F(ready(l0))")
    assert e.value.file == str(bad)
    assert e.value.line is not None and e.value.line >= 3
    assert e.value.column is not None
    assert isinstance(e.value, quasar.Error)


def test_option_errors():
    with pytest.raises(quasar.UsageError):
        quasar.solve(example("tests/games/minmax-2.json"), objective="maxmin")
    with pytest.raises(quasar.FileError):
        quasar.solve(example("tests/games/no-such-scenario.json"))
    with pytest.raises(TypeError):
        quasar.solve(example("tests/games/minmax-2.json"), aliases=["p01=on(b0,l1)"])
    with pytest.raises(quasar.UsageError):
        quasar.solve(task="F(a)")  # no problem


def test_timeout():
    with pytest.raises(quasar.TimeLimitError) as e:
        quasar.solve(example("aria-lab/scenario.json"), timeout=1e-9)
    assert isinstance(e.value, TimeoutError)
    assert e.value.kind == "time_limit"


def test_numbers_are_never_truncated():
    # issue 20: human_bound=2.7 was 2 and budget=5.9 was 5; now a TypeError, as any
    # non-integer (bool included) is.
    game = example("tests/games/minmax-2.json")
    with pytest.raises(TypeError, match="human_bound must be an integer"):
        quasar.solve(game, human_bound=2.7)
    with pytest.raises(TypeError, match="budget must be an integer"):
        quasar.solve(game, objective="regret", budget=5.9)
    with pytest.raises(TypeError, match="node_limit must be an integer"):
        quasar.solve(game, node_limit=True)
    with pytest.raises(ValueError, match="budget must be an integer from 0 to 2147483647"):
        quasar.solve(game, objective="regret", budget=2**40)
    with pytest.raises(ValueError, match="human_bound must be an integer from 0 to 4294967295"):
        quasar.solve(game, human_bound=-1)
    r = quasar.solve(game)
    with pytest.raises(TypeError, match="seed must be an integer"):
        r.rollout("random", seed=1.5)


def test_an_empty_task_is_an_error():
    with pytest.raises(ValueError, match="task is empty"):
        quasar.solve(example("tests/games/minmax-2.json"), task="")


def test_a_nul_in_a_path_is_an_error():
    with pytest.raises(ValueError, match="NUL"):
        quasar.solve(example("tests/games/minmax-2.json") + "\0ignored")
    with pytest.raises(ValueError, match="NUL"):
        quasar.solve(problem=example("tests/games/problem.pddl") + "\0x", task="F(a)")


def test_timeout_is_read_as_the_cli_reads_it():
    game = example("tests/games/minmax-2.json")
    for bad in (0, -1, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="timeout must be a finite number"):
            quasar.solve(game, timeout=bad)
        with pytest.raises(ValueError, match="timeout must be a finite number"):
            quasar.dfa("F(a)", timeout=bad)
    # Huge limits mean no practical limit (they overflowed into "time limit reached").
    assert quasar.solve(game, timeout=1e19).value == 9
    assert quasar.dfa("F(a)", timeout=1e300).states == 2


def test_warnings_reach_python(tmp_path):
    # A domain whose human action is not named as the default rule expects: the game is
    # one-player, and the result says so (as `quasar solve` does on stderr and in --json).
    text = (SOURCE_DIR / "domains" / "franka-hri.pddl").read_text().replace("human-move",
                                                                           "person-move")
    dom = tmp_path / "domain.pddl"
    dom.write_text(text)
    prob = tmp_path / "problem.pddl"  # naming the shipped domain (the reference's does not)
    prob.write_text(pathlib.Path(example("tests/games/problem.pddl")).read_text().replace(
        "dynamic_franka_box_world", "franka-hri"))
    r = quasar.solve(domain=str(dom), problem=str(prob), task='F("on(b0,l1)")')
    assert len(r.warnings) == 1 and "no action is the human's" in r.warnings[0]
    assert r.as_dict()["warnings"] == r.warnings
    assert quasar.solve(domain=DOMAIN, problem=str(prob), task='F("on(b0,l1)")').warnings == []
    with pytest.raises(quasar.UsageError, match="the human action 'nobody'"):
        quasar.solve(example("tests/games/minmax-2.json"), human_actions=["nobody"])


def test_regret_vector_8_2():
    # REFERENCE-SEMANTICS §8.2, f = 2: regret 7, min budget 8, B = ceil(1.25 x 8) = 10.
    r = quasar.solve(example("tests/regret/regret-f2.json"))
    assert (r.value, r.min_budget, r.budget) == (7, 8, 10)
    assert r.format == "quasar-regret-result/1"
    assert r.objective == "regret"
    cli = cli_json("solve", example("tests/regret/regret-f2.json"))
    assert set(r.as_dict()) == set(cli)
    # A given budget overrides the factor.
    assert quasar.solve(example("tests/regret/regret-f2.json"), budget=8).budget == 8
    with pytest.raises(quasar.UsageError):
        quasar.solve(example("tests/regret/regret-f2.json"), budget=3)  # below the min budget


def test_regret_strategy_has_memory():
    r = quasar.solve(example("tests/regret/regret-f2.json"))
    strategy = r.strategy
    assert strategy.json()["format"] == "quasar-regret-strategy/1"
    states = list(strategy)
    assert states[0]["u"] == 0 and states[0]["b"] is None
    for s in states:
        assert strategy.actions(s["atoms"], dfa=s["dfa"], u=s["u"], b=s["b"]) == s["optimal"]
        assert strategy.value(s["atoms"], dfa=s["dfa"], u=s["u"], b=s["b"]) == s["regret"]
    assert strategy.actions(states[0]["atoms"]) == states[0]["optimal"]  # initial memory
    play = r.rollout("adversarial")
    assert play["format"] == "quasar-regret-rollout/1"
    assert play["reached"] and play["regret"] <= 7
    assert all(st["utility"] <= 10 for st in play["steps"])  # never beyond the budget
    with pytest.raises(quasar.UsageError):
        quasar.solve(example("tests/games/minmax-2.json")).strategy.actions(states[0]["atoms"], u=1)


def test_aria_lab_regret():
    # The ARIA LAB scenario solves for regret: worst-case regret 12 within B = 35.
    r = quasar.solve(example("aria-lab/scenario.json"))
    assert (r.objective, r.value, r.min_budget, r.budget) == ("regret", 12, 28, 35)


def test_play_in_the_viewers_format(aria_lab, tmp_path):
    # The regret strategy of ARIA LAB played against the worst human, in the format
    # `quasar view` reads: the same play as the rollout, and the CLI's viewer accepts it.
    play = aria_lab.play("adversarial")
    assert (play["format"], play["version"]) == ("quasar-play", 1)
    assert play["regret"] is True and play["finished"] is True
    rollout = aria_lab.rollout("adversarial")
    assert play["play_regret"] == rollout["regret"]
    assert len(play["steps"]) == len(rollout["steps"])
    assert [s["robot"]["name"] for s in play["steps"]] == [s["robot"] for s in rollout["steps"]]
    assert play["total_cost"] <= aria_lab.budget
    saved = tmp_path / "play.json"
    aria_lab.write_play(saved, "cooperative")
    assert json.loads(saved.read_text()) == aria_lab.play("cooperative")
    page = tmp_path / "page.html"
    run_cli("view", saved, "--output", page)
    assert "<svg" in page.read_text()
    direct = tmp_path / "direct.html"
    aria_lab.write_play(direct, "cooperative")
    assert direct.read_text() == page.read_text()
    with pytest.raises(quasar.UsageError, match="no winning strategy"):
        quasar.solve(example("tests/games/minmax-1.json")).play()


def test_lost_game_is_explained():
    # examples/explain/blockable.json: the human moves b1 onto l7 just as b0 is released.
    r = quasar.solve(example("explain/blockable.json"))
    assert not r.winning
    e = r.explanation
    assert e["dead_step"] == 4
    assert e["moves_that_matter"] == [4]
    assert e["largest_realizable_bound"] == 0
    assert e["blockable_conjuncts"] == ["G !p17"]
    assert e["witness"]["steps"][3]["human"] == "human-move(b1,l6,l7)"
    # The same object as `quasar solve --explain --json` prints.
    assert e == cli_json("solve", example("explain/blockable.json"), "--explain")["explanation"]
    # The strategy of a lost game is the human's counter-strategy file.
    s = r.strategy.json()
    assert s["format"] == "quasar-counter-strategy/1"
    assert s["explanation"]["dead_step"] == 4
    assert len(r.strategy) == len(s["states"]) > 1
    # A winning game has no explanation.
    assert quasar.solve(example("tests/games/minmax-2.json")).explanation is None


def test_sweep_equals_the_cli_and_independent_solves():
    s = quasar.sweep(example("tests/games/minmax-2.json"), max_human_bound=2)
    assert s == json.loads(run_cli("analyze", example("tests/games/minmax-2.json"), "--json",
                                   "--max-human-bound", "2").stdout)
    assert [p["human_bound"] for p in s["by_human_bound"]] == [0, 1, 2]
    for p in s["by_human_bound"]:
        k = p["human_bound"]
        scenario = example("tests/games/minmax-2.json")
        assert p["min_budget"] == quasar.solve(scenario, human_bound=k, engine="symbolic").value
        assert p["coop_value"] == quasar.solve(scenario, human_bound=k, objective="coop").value
    assert s["by_budget"][0] == {"budget": 9, "regret": quasar.solve(
        example("tests/games/minmax-2.json"), objective="regret", budget=9).value}
    with pytest.raises(TypeError, match="sweep"):
        quasar.sweep(example("tests/games/minmax-2.json"), no_such_option=1)


def test_admissible_objectives_through_the_strategy_contract():
    # simple_problem: min budget 12, B = ceil(1.25 x 12) = 15 (issue 23).
    r = quasar.solve(example("iros23/simple_problem.json"), objective="admissible-winning")
    assert (r.objective, r.value, r.coop_value, r.budget) == ("admissible-winning", 12, 12, 15)
    assert r.format == "quasar-admissible-result/1"
    assert set(r.as_dict()) <= set(cli_json("solve", example("iros23/simple_problem.json"),
                                            "--objective", "admissible-winning")) | {"warnings"}
    strategy = r.strategy.json()
    assert strategy["format"] == "quasar-strategy/1" and strategy["permissive"] is True
    assert strategy["states"][0]["cost"] == 0 and strategy["states"][0]["lock"] == 0
    for policy in quasar.POLICIES + ("epsilon-greedy",):
        play = r.rollout(policy, seed=2, epsilon=0.5)
        assert play["reached"] and play["total_cost"] <= 15, policy
        assert all("promise" in st["memory"] for st in play["steps"])
    sim = r.simulate(40, seed=1)
    assert sim["format"] == "quasar-simulation/1"
    assert [h["successes"] for h in sim["humans"]] == [40, 40, 40, 40]
    assert sim["humans"][0]["mean_cost"] == 12.0
    with pytest.raises(ValueError):
        r.rollout("epsilon-greedy", epsilon=1.5)
    with pytest.raises(quasar.UsageError):
        r.strategy.actions(strategy["states"][0]["atoms"])  # positions carry memory
    be = quasar.solve(example("iros23/simple_problem.json"), objective="best-effort", budget=13)
    assert be.rollout("adversarial")["reached"]


def _position(e):
    return (e.kind, e.file, e.line, e.column)


def test_every_exception_type_with_its_position(tmp_path):
    # issue 20: every quasar.Error subclass Python can meet, raised by a real run, with its
    # kind, and file/line/column where the error has a place in a file (None elsewhere).
    game = example("tests/games/minmax-2.json")
    bad = tmp_path / "bad.json"
    bad.write_text('{"problem": "p.pddl",\n  "task": "F(a)",\n  "weight": }\n')
    with pytest.raises(quasar.InputError) as e:  # a scenario's JSON
        quasar.solve(str(bad))
    assert _position(e.value) == ("input", str(bad), 3, 13)
    with pytest.raises(quasar.InputError) as e:  # a formula
        quasar.solve(game, task="F(p01 &")
    assert _position(e.value) == ("input", "<task>", 1, 8)
    with pytest.raises(quasar.UsageError) as e:
        quasar.solve(game, objective="maxmin")
    assert _position(e.value) == ("usage", None, None, None)
    missing = str(tmp_path / "missing.json")
    with pytest.raises(quasar.FileError) as e:
        quasar.solve(missing)
    assert _position(e.value) == ("io", missing, None, None)
    assert str(e.value) == f"{missing}: cannot read scenario file: No such file or directory"
    with pytest.raises(quasar.TimeLimitError) as e:
        quasar.solve(example("aria-lab/scenario.json"), timeout=1e-9)
    assert _position(e.value) == ("time_limit", None, None, None)
    assert isinstance(e.value, TimeoutError)
    with pytest.raises(quasar.NodeLimitError) as e:
        quasar.solve(game, engine="symbolic", node_limit=50)
    assert _position(e.value) == ("node_limit", None, None, None)
    assert "50 nodes" in e.value.message
    with pytest.raises(quasar.MemoryLimitError) as e:  # a budget too large to unroll
        quasar.solve(game, objective="admissible-winning", budget=2**31 - 1)
    assert _position(e.value) == ("memory_limit", None, None, None)
    assert isinstance(e.value, MemoryError)
    # InternalError is a bug: no input raises it; it is still a quasar.Error.
    for t in (quasar.InputError, quasar.UsageError, quasar.FileError, quasar.TimeLimitError,
              quasar.NodeLimitError, quasar.MemoryLimitError, quasar.InternalError):
        assert issubclass(t, quasar.Error)

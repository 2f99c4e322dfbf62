"""quasar — symbolic quantitative reactive synthesis for human-robot manipulation.

    import quasar
    r = quasar.solve(scenario="examples/aria-lab/scenario.json")
    r.value                      # 28, the min budget
    r.objective, r.iterations    # every key of `quasar solve --json` is an attribute
    r.strategy.actions(["ready(else)", "on(b0,l0)", ...])   # optimal actions at a state
    for state in r.strategy: ...                            # the strategy's outcome
    r.rollout("adversarial")     # a play against a human policy (dict)
    r.play("adversarial")        # the same play in the viewer's format (quasar view)
    quasar.dfa("F(a & XF b)").hoa

Everything runs in C++ (the library's façade, the same pipeline as `quasar solve`); solve
releases the GIL and honours `timeout=` (seconds). Errors raise quasar.Error subclasses
with .kind, .message and .file/.line/.column for input errors. The JSON formats are
documented in docs/formats.md.
"""

import json as _json
import math as _math
import operator as _operator

from . import _quasar
from ._quasar import (Error, FileError, InputError, InternalError, MemoryLimitError,
                      NodeLimitError, TimeLimitError, UsageError)

__version__ = _quasar.version()
__all__ = ["solve", "sweep", "dfa", "Result", "Strategy", "Dfa", "POLICIES", "Error", "InputError",
           "UsageError", "TimeLimitError", "NodeLimitError", "MemoryLimitError", "FileError",
           "InternalError"]

#: The human policies rollouts can play.
POLICIES = ("adversarial", "cooperative", "pass", "random")


def _strings(name, value):
    if isinstance(value, str) or not hasattr(value, "__iter__"):
        raise TypeError(f"{name} must be a list of strings, not {type(value).__name__}")
    out = list(value)
    for v in out:
        if not isinstance(v, str):
            raise TypeError(f"{name} must contain strings, not {type(v).__name__}")
    return out


def _integer(name, value, lo=0, hi=2**64 - 1):
    """An int (or an object with __index__) in [lo, hi], never a float truncated: 2.7 is a
    TypeError, an int out of range a ValueError naming the range."""
    if isinstance(value, bool):
        raise TypeError(f"{name} must be an integer, not bool")
    try:
        v = _operator.index(value)
    except TypeError:
        raise TypeError(f"{name} must be an integer, not {type(value).__name__} "
                        f"({value!r})") from None
    if not lo <= v <= hi:
        raise ValueError(f"{name} must be an integer from {lo} to {hi}, not {v}")
    return v


def _epsilon(epsilon):
    if isinstance(epsilon, bool) or not isinstance(epsilon, (int, float)) or not 0 <= epsilon <= 1:
        raise ValueError(f"epsilon must be a number in [0, 1], not {epsilon!r}")
    return float(epsilon)


def _play_args(policy, seed, max_steps):
    return str(policy), _integer("seed", seed), _integer("max_steps", max_steps, 0, 2**32 - 1)


def _path(name, value):
    """A file path as text; a NUL would cut it short in C, so it is refused here."""
    text = str(value)
    if "\0" in text:
        raise ValueError(f"{name}: the path contains a NUL character")
    return text


def _timeout(value):
    """Seconds, as every subcommand reads --timeout: finite and > 0 (above 1e9 = no practical
    limit); 0, negatives, NaN and infinity are ValueError."""
    t = float(value)
    if not (t > 0) or _math.isinf(t):
        raise ValueError(f"timeout must be a finite number of seconds > 0, not {value!r}")
    return t


def _mapping(name, value, kind):
    if not isinstance(value, dict):
        raise TypeError(f"{name} must be a dict, not {type(value).__name__}")
    for k, v in value.items():
        if not isinstance(k, str) or not isinstance(v, kind):
            raise TypeError(f"{name} must map strings to {getattr(kind, '__name__', 'numeric')} values")
    return dict(value)


def solve(scenario=None, *, domain=None, problem=None, task=None, aliases=None,
          alias_pij=None, facts=None, set=None, weight=None, turns=None, human_bound=None,
          human_prefixes=None, human_actions=None, unit_costs=None, objective=None, engine=None, tr=None,
          algorithm=None, product=None, ltlf_backend=None, timeout=None, node_limit=0,
          verify=False, budget=None, reg_factor=None, count_graphs=False):
    """Solve a scenario file and/or a world (domain, problem) with a task.

    Keyword arguments override the scenario file's settings, as the flags of
    `quasar solve` do: aliases={"p01": "on(b0,l1)"}, facts=["top(l2)"], set={"weight": 3},
    objective="minmax"|"coop"|"qual"|"regret"|"admissible"|"admissible-winning"|"best-effort",
    engine="explicit"|"symbolic",
    tr="monolithic"|"partitioned", algorithm="vi"|"dijkstra"|"cost-layered"|"fast",
    product="full"|"reachable", timeout=seconds, node_limit=nodes, verify=True;
    regret and admissible objectives: budget=B or reg_factor="1.25", count_graphs=True.
    Returns a Result; raises quasar.Error subclasses.
    """
    return Result(_quasar.solve(*_build(**locals())))


def sweep(scenario=None, *, max_human_bound=10, **kwargs):
    """What if (`quasar analyze --json`, docs/formats.md): a dict with "by_human_bound"
    (min budget and cooperative value for K = 0 … max_human_bound, stopping after the first
    lost K), "by_budget" (regret per budget B), "by_goal" (min budget of each top-level
    conjunct, then of the whole task), "min_budget" and "default_budget". Takes solve()'s
    keyword arguments; each point is one solve."""
    if int(max_human_bound) < 0:
        raise ValueError("max_human_bound must not be negative")
    try:
        p, o = _build(scenario, **kwargs)
    except TypeError as e:
        raise TypeError(str(e).replace("_build()", "sweep()")) from None
    return _json.loads(_quasar.analyze_json(p, o, int(max_human_bound)))


def _build(scenario=None, *, domain=None, problem=None, task=None, aliases=None,
           alias_pij=None, facts=None, set=None, weight=None, turns=None, human_bound=None,
           human_prefixes=None, human_actions=None, unit_costs=None, objective=None,
           engine=None, tr=None, algorithm=None, product=None, ltlf_backend=None,
           timeout=None, node_limit=0, verify=False, budget=None, reg_factor=None,
           count_graphs=False):
    """The Problem and SolveOptions of solve()'s arguments."""
    p = _quasar.Problem()
    if scenario is not None:
        p.scenario = _path("scenario", scenario)
    for key, val in (("domain", domain), ("problem", problem)):
        if val is not None:
            setattr(p, key, _path(key, val))
    if task is not None and str(task) == "":
        # "" used to mean "the scenario's task" in silence.
        raise ValueError("task is empty (leave it out to use the scenario's task)")
    for key, val in (("task", task), ("turns", turns)):
        if val is not None:
            setattr(p, key, str(val))
    if aliases is not None:
        p.aliases = _mapping("aliases", aliases, str)
    if alias_pij is not None:
        p.alias_pij = bool(alias_pij)
    if facts is not None:
        p.facts = _strings("facts", facts)
    if set is not None:
        p.set = {k: float(v) for k, v in _mapping("set", set, (int, float)).items()}
    if weight is not None:
        p.weight = float(weight)
    if human_bound is not None:
        p.human_bound = _integer("human_bound", human_bound, 0, 2**32 - 1)
    if human_prefixes is not None:
        p.human_prefixes = _strings("human_prefixes", human_prefixes)
    if human_actions is not None:
        p.human_actions = _strings("human_actions", human_actions)
    if unit_costs is not None:
        p.unit_costs = bool(unit_costs)
    o = _quasar.SolveOptions()
    for key, val in (("objective", objective), ("engine", engine), ("tr", tr),
                     ("algorithm", algorithm), ("product", product),
                     ("ltlf_backend", ltlf_backend)):
        if val is not None:
            setattr(o, key, str(val))
    if timeout is not None:
        o.timeout_s = _timeout(timeout)
    o.node_limit = _integer("node_limit", node_limit)
    o.verify = bool(verify)
    if budget is not None:
        o.budget = _integer("budget", budget, 0, 2**31 - 1)
    if reg_factor is not None:
        o.reg_factor = str(reg_factor)
    o.count_graphs = bool(count_graphs)
    return p, o


class Result:
    """A solved problem: .value plus every key of `quasar solve --json` as an attribute."""

    def __init__(self, core):
        self._core = core
        self._report = _json.loads(core.json())

    @property
    def value(self):
        """The value at the initial state (min budget, ...); None if no winning strategy."""
        return self._report["value"]

    def __getattr__(self, name):
        report = self.__dict__.get("_report")
        if report is not None and name in report:
            return report[name]
        raise AttributeError(f"quasar.Result has no attribute {name!r}")

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self._report))

    def as_dict(self):
        """The `quasar solve --json` object (format "quasar-result/1")."""
        return _json.loads(self._core.json())

    @property
    def strategy(self):
        return Strategy(self._core)

    @property
    def explanation(self):
        """Why the game is lost (None when the robot wins): a dict with "dead_step",
        "moves_that_matter", "largest_realizable_bound", "blockable_conjuncts" and "witness",
        as in `quasar solve --json` (docs/formats.md). Re-solves the task once per top-level
        conjunct; the result is kept."""
        if "_explanation" not in self.__dict__:
            text = self._core.explanation_json(True)
            self.__dict__["_explanation"] = _json.loads(text) if text else None
        return self.__dict__["_explanation"]

    def rollout(self, policy="adversarial", seed=0, max_steps=1000, epsilon=0.1):
        """A play of the strategy against a human policy (one of POLICIES, or
        "epsilon-greedy": cooperative, but a random response with probability epsilon), as
        a dict in the "quasar-rollout/1" format."""
        return _json.loads(self._core.rollout_json(*_play_args(policy, seed, max_steps),
                                                   _epsilon(epsilon)))

    def simulate(self, runs, seed=0, max_steps=1000, epsilon=0.1):
        """`quasar solve --simulate RUNS` as a dict ("quasar-simulation/1"): per human type
        (adversarial, cooperative, random, epsilon-greedy) the success rate and the mean
        cost with their 95% confidence half-widths."""
        return _json.loads(self._core.simulation_json(
            _integer("runs", runs, 1, 2**63 - 1), *_play_args("", seed, max_steps)[1:],
            _epsilon(epsilon)))

    def rollouts(self, policies=POLICIES, seed=0, max_steps=1000):
        """{policy: rollout} for several human policies."""
        return {p: self.rollout(p, seed, max_steps) for p in policies}

    def play(self, policy="adversarial", seed=0, max_steps=1000):
        """The same play in the format the viewer reads ("quasar-play/1": what
        `quasar play --record` writes and `quasar view` turns into a replay page), as a dict."""
        return _json.loads(self._core.play_json(*_play_args(policy, seed, max_steps)))

    def write_play(self, path, policy="adversarial", seed=0, max_steps=1000):
        """Writes that play to `path` as JSON (for `quasar view PATH`), or, when `path` ends
        in .html, its self-contained replay page."""
        path = str(path)
        if path.endswith(".html"):
            text = self._core.play_html(*_play_args(policy, seed, max_steps))
        else:
            text = self._core.play_json(*_play_args(policy, seed, max_steps)) + "\n"
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)

    def prism(self):
        """The reachable product game as a PRISM-games model (text)."""
        return self._core.prism_model()

    def __repr__(self):
        return (f"<quasar.Result objective={self._report['objective']} "
                f"engine={self._report['engine']} value={self.value}>")


class Strategy:
    """The robot's strategy: query it at a state given by its true atoms, or iterate over
    the states of its outcome (dicts in the "quasar-strategy/1" format, initial first)."""

    def __init__(self, core):
        self._core = core
        self._json = None

    def actions(self, atoms, dfa=None, k=None, u=None, b=None):
        """Optimal robot actions at a state (atom spellings or aliases), the deterministic
        choice first; dfa = task DFA state (default: the initial one), k = human moves left.
        Regret strategies have memory: u = cost so far (default 0), b = best alternative so
        far (default None = none yet)."""
        return self._core.optimal_actions(_strings("atoms", atoms), dfa, k, u, b)

    def action(self, atoms, dfa=None, k=None, u=None, b=None):
        """The strategy's action at a state, or None (accepting or losing)."""
        acts = self.actions(atoms, dfa, k, u, b)
        return acts[0] if acts else None

    def value(self, atoms, dfa=None, k=None, u=None, b=None):
        """The state's value (regret strategies: its regret value); None = losing."""
        return self._core.value_at(_strings("atoms", atoms), dfa, k, u, b)

    def dfa_step(self, dfa, atoms):
        """The task DFA state after moving to a state with these atoms."""
        return self._core.dfa_step(dfa, _strings("atoms", atoms))

    @property
    def dfa_initial(self):
        return self._core.dfa_initial()

    def json(self):
        """The strategy file `quasar solve --strategy-out` writes, as a dict."""
        if self._json is None:
            self._json = _json.loads(self._core.strategy_json())
        return self._json

    def __iter__(self):
        return iter(self.json()["states"])

    def __len__(self):
        return len(self.json()["states"])


class Dfa:
    """The minimal DFA of an LTLf formula."""

    def __init__(self, core, formula):
        self.formula = formula
        self.propositions = list(core.propositions)
        self.states = int(core.num_states)
        self.initial = int(core.initial)
        self.accepting = [s for s, a in enumerate(core.accepting) if a]
        #: (from, to, guard) triples; guards over the propositions, e.g. "a & !b", "true"
        self.edges = [tuple(e) for e in core.edges]
        self.hoa = core.hoa
        self.dot = core.dot
        #: the DOT LTLf2DFA (MONA) writes: states numbered from 1, guards like "~a & b"
        self.dot_ltlf2dfa = core.dot_ltlf2dfa

    def __repr__(self):
        return f"<quasar.Dfa {self.formula!r}: {self.states} states>"


def dfa(formula, backend="native", timeout=None):
    """Translate an LTLf formula (finite non-empty traces) into its minimal DFA."""
    if not isinstance(formula, str):
        raise TypeError("formula must be a string")
    t = 0.0 if timeout is None else _timeout(timeout)
    return Dfa(_quasar.dfa(formula, str(backend), t), formula)

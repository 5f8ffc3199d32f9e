# The Python module mrsc: load a model, edit robots and probabilities, check, analyze, simulate, crosscheck, synthesize.
# The numbers are the C++ facade's (api/Facade.hpp), so .to_dict() is exactly the command's --json.
"""mrsc: check, analyse and simulate controllers for minimalist multi-robot systems (Jones 2005).

    import mrsc
    model = mrsc.load("examples/construction/task1-dact-nois-nocomm.yaml")
    r = mrsc.analyze(model.with_robots(4), solver="rational")
    r.p_success          # a fractions.Fraction with solver="rational", else a float
    r.to_dict()          # the object `mrsc analyze --json` prints

See docs/library.md.
"""

import copy
import json
import os
from fractions import Fraction

from ._mrsc import (  # noqa: F401  (re-exported)
    AnalysisError,
    LimitError,
    Model,
    ModelError,
    ResourceError,
    StoppedError,
    DEFAULT_MAX_ROUNDS,
    DEFAULT_SEED,
    DEFAULT_TRIALS,
)
from . import _mrsc

__all__ = ["load", "load_construction", "check", "analyze", "sweep", "simulate", "crosscheck", "synthesize", "Model", "Result", "ModelError",
           "LimitError", "AnalysisError", "ResourceError", "StoppedError"]

DEFAULT_MAX_STATES = 10_000_000


def _probability_text(value):
    # The exact text the model file would hold: a Fraction as p/q, a float by its shortest repr
    # ("0.115"), which the reader takes as that exact decimal, as it does in a file.
    if isinstance(value, bool):
        raise TypeError("a probability must be a number or a string, not a bool")
    if isinstance(value, Fraction):
        return f"{value.numerator}/{value.denominator}"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return value
    raise TypeError(f"a probability must be a number, a Fraction or a string, not {type(value).__name__}")


def _with_parameter(self, name, value):
    """A copy with one probability set by name (see Model.parameters()): "O(STATE, OBSERVATION)",
    a rule's text without " = p" such as "Act(<x>, *, {}, <a>)", or "act[K]", "istate[K]", "comm[K]"."""
    return self._with_parameter(name, _probability_text(value))


def _with_parameters(self, values):
    """A copy with several set at once, {name: value, ...} (names as for with_parameter, or declared
    parameters), validated once after all of them: as several --param NAME=VALUE of a command, so that
    two observations of one state can be moved together (one at a time, the first would break the sum)."""
    return self._with_parameters([(name, _probability_text(value)) for name, value in dict(values).items()])


Model.with_parameter = _with_parameter
Model.with_parameters = _with_parameters


def load(path_or_text, name=None, max_input_bytes=None):
    """A model from an mrsc/1 file, or from YAML text (anything with a line break or starting with
    'format:'). Raises ModelError (a ValueError) with file:line:column."""
    text = str(path_or_text) if isinstance(path_or_text, os.PathLike) else path_or_text
    if "\n" in text or text.lstrip().startswith("format:"):
        return _mrsc._load_text(text, name or "<string>")
    if max_input_bytes is None:
        return _mrsc._load_file(text)
    return _mrsc._load_file(text, max_input_bytes)


def load_construction(layout, controller="", noise=None, all_actions=False, noise_off=False):
    """A construction layout (mrsc-construction/1) made into a model as `mrsc construction LAYOUT
    --controller FILE` does; `noise` overrides the layout's noise by name, e.g.
    {"flush_as_corner": Fraction(1, 10)}."""
    pairs = [(k, _probability_text(v)) for k, v in (noise or {}).items()]
    return _mrsc._load_construction(str(layout), str(controller), all_actions, noise_off, pairs)


def _exact(value):
    return None if value is None else Fraction(value)


class Result:
    """A run's result: its fields as attributes, and .to_dict(), the command's --json object.
    With solver="rational" the probabilities and expected rounds are fractions.Fraction."""

    def __init__(self, data):
        self._data = data
        for key, value in data.items():
            setattr(self, key, value)

    def to_dict(self):
        return copy.deepcopy(self._data)

    def __repr__(self):
        fields = ", ".join(f"{k}={getattr(self, k)!r}" for k in ("p_success", "p_failure") if hasattr(self, k))
        return f"<mrsc.{type(self).__name__} {fields}>"


class AnalyzeResult(Result):
    def __init__(self, data):
        super().__init__(data)
        if "p_success_exact" in data:  # the rational solver: the exact values take the attributes
            for key in ("p_success", "p_failure", "p_stuck", "expected_rounds", "expected_rounds_success"):
                setattr(self, key, _exact(data[key + "_exact"]))
            self.terminal = {k: Fraction(v) for k, v in data["terminal_exact"].items()}
            self.reach = {k: Fraction(v) for k, v in data["reach_exact"].items()}


class CheckResult(Result):
    pass


class SimulateResult(Result):
    pass


def check(model, robots=None, max_states=DEFAULT_MAX_STATES, no_chain=False, time_limit=None):
    """`mrsc check`: the summary and the design checks (docs/checks.md)."""
    return CheckResult(json.loads(_mrsc._check(model, robots, max_states, no_chain, time_limit)))


def analyze(model, solver="topological", horizon=None, robots=None, max_states=DEFAULT_MAX_STATES, explain=False,
            paths=5, no_lumping=False, properties=(), threads=0, time_limit=None):
    """`mrsc analyze`: the exact analysis (docs/exact-analysis.md), the chain built and solved on
    `threads` threads (0: every hardware thread; the numbers are the same for any number). The GIL is
    released while it runs; Ctrl-C stops it (KeyboardInterrupt)."""
    data = _mrsc._analyze(model, robots, solver, max_states, horizon, explain, paths, no_lumping, list(properties),
                          threads, time_limit)
    return AnalyzeResult(json.loads(data))


def sweep(model, param, robots=(), solver="topological", max_states=DEFAULT_MAX_STATES, threads=0, bounds=False,
          bound_gap=1e-3, time_limit=None):
    """`mrsc sweep MODEL --param NAME=FROM:TO:STEPS --json` (docs/exact-analysis.md, "Sweeps"): the exact
    P(success), P(failure), P(stuck) and E[rounds] at each point of the grid, for each number of robots
    in `robots` (default the model's); with bounds=True also sound bounds of P(success) over each cell.
    Other parameters are held by model.with_parameter(NAME, VALUE). Returns the command's --json
    object as a dict."""
    return json.loads(_mrsc._sweep(model, param, [int(n) for n in robots], solver, max_states, threads, bounds,
                                   float(bound_gap), time_limit))


def simulate(model, trials=DEFAULT_TRIALS, seed=DEFAULT_SEED, robots=None, precision=None, stop="hoeffding",
             confidence=0.95, interval="wilson", threads=0, max_rounds=DEFAULT_MAX_ROUNDS, time_limit=None):
    """`mrsc simulate`: Monte Carlo estimates with confidence intervals. The same seed gives the same
    numbers as the command, for any number of threads."""
    data = _mrsc._simulate(model, robots, trials, precision, stop, confidence, interval, seed, threads, max_rounds, time_limit)
    return SimulateResult(json.loads(data))


class SynthesizeResult(Result):
    """`mrsc synth --json`'s fields, plus .model (the synthesized model, an mrsc.Model that keeps the
    input's robots) and .file_text (what `mrsc synth -o FILE` writes)."""

    def __init__(self, data, model, file_text):
        super().__init__(data)
        self.model = model
        self.file_text = file_text

    def __repr__(self):
        return f"<mrsc.SynthesizeResult {self.method}, {self._data['class']}, P(success) {self.analysis['p_success']!r}>"


def synthesize(model, method, robots=None, evaluator="exact", trials=10000, seed=1, max_states=DEFAULT_MAX_STATES,
               threads=0, noise_floor=None, optimizer="ga", objective="success", horizon=None, digits=4, population=20,
               generations=30, time_limit=None):
    """`mrsc synth MODEL --method METHOD` (docs/synthesis.md): a controller for the model's world and task,
    its analysis and design checks. noise_floor=None is `--noise-floor auto`. The GIL is released while
    it runs; Ctrl-C stops it (KeyboardInterrupt)."""
    data, result_model, text = _mrsc._synthesize(model, method, robots, evaluator, trials, seed, max_states, threads,
                                                 noise_floor, optimizer, objective, horizon, digits, population,
                                                 generations, time_limit)
    return SynthesizeResult(json.loads(data), result_model, text)


class CrosscheckResult(Result):
    pass


def crosscheck(model, trials=DEFAULT_TRIALS, seed=DEFAULT_SEED, robots=None, solver="topological",
               max_states=DEFAULT_MAX_STATES, no_lumping=False, confidence=0.95, interval="wilson", threads=0,
               max_rounds=DEFAULT_MAX_ROUNDS, time_limit=None):
    """`mrsc crosscheck`: the exact analysis and a Monte Carlo run side by side; .agree is whether every
    interval covers its exact value."""
    data = _mrsc._crosscheck(model, robots, solver, max_states, no_lumping, trials, confidence, interval, seed, threads,
                             max_rounds, time_limit)
    return CrosscheckResult(json.loads(data))

"""A study plan (app/python/README.md, Studies): a TOML file naming a robot, scripts (runs) or
routes (plans), optional worlds and faults, and a [grid] of overrides (every combination is run) or a [random] sample of
them. Expanded into runs, each keyed by a hash of its inputs."""

import hashlib
import itertools
import json
import math
import os
import re
import tomllib

import numpy as np

from .runner import FIGURES, PLAN_FIGURES

TOP_KEYS = ("robot", "scripts", "routes", "worlds", "faults", "grid", "random", "plot")
FAULT_KEYS = ("drive", "steer")
# The most runs a plan may make (scripts x worlds x faults x combinations): a million runs of a
# second's simulation are days of a machine's time, and a grid of ten keys of ten values each
# (10^10) is a typo that must not fill the memory before it is refused.
MAX_RUNS = 1_000_000


class PlanError(ValueError):
    """A plan that cannot be run: "<file>:<line>: <message>"."""


def _line_of(text, key):
    """The line where `key` is given (as `key =` or a `[key]` header), else 0."""
    pattern = re.compile(r'^\s*(\[\s*)?("?)' + re.escape(key) + r'\2\s*(=|\])')
    for number, line in enumerate(text.splitlines(), 1):
        if pattern.match(line):
            return number
    return 0


class _Where:
    def __init__(self, source, text):
        self.source, self.text = source, text

    def error(self, key, message):
        line = (_line_of(self.text, key) or _line_of(self.text, key.split(".")[-1])) if key else 0
        return PlanError(f"{self.source}:{line}: {message}" if line else
                         f"{self.source}: {message}")


def _flatten(table, prefix=""):
    """[grid] keys as written ("geometry.caster_offset" = [...]) or as nested tables."""
    out = {}
    for k, v in table.items():
        name = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(_flatten(v, name + "."))
        else:
            out[name] = v
    return out


def _resolve(name, folder, base):
    """A bare name means the shipped asset; a path is taken from the plan's folder."""
    if "/" not in name and not name.endswith(".toml"):
        return name if folder is None else os.path.join(base, folder, name + ".toml")
    return name if os.path.isabs(name) else os.path.normpath(os.path.join(base, name))


def run_id(inputs):
    """A run's key: a hash of what it runs (the plan's names and values, not resolved paths)."""
    text = json.dumps(inputs, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _repeat(values):
    """The first value given twice (1 and 1.0 are the same value), else None."""
    for i, v in enumerate(values):
        if v in values[:i]:
            return v
    return None


def fault_text(fault):
    """A fault table as a cell: "drive=0,1.05;steer=1,2" ("" for none)."""
    return ";".join(f"{k}={','.join(repr(x) for x in fault[k])}" for k in FAULT_KEYS if k in fault)


class Plan:
    def __init__(self, source, text, data, base):
        where = _Where(source, text)
        self.source = source
        self._where = where
        for key in data:
            if key not in TOP_KEYS:
                raise where.error(key, f"unknown key '{key}' (known: {', '.join(TOP_KEYS)})")
        if "robot" not in data or not isinstance(data["robot"], str):
            raise where.error("robot", "needs `robot`, a robot name or a path")
        # runs of demo scripts, or plans of routes (each row its plan's figures)
        self.kind = "routes" if "routes" in data else "scripts"
        if "routes" in data and "scripts" in data:
            raise where.error("routes", "give `scripts` (runs) or `routes` (plans), not both")
        if self.kind == "routes" and "faults" in data:
            raise where.error("faults", "`faults` are for runs of scripts, not for plans of routes")
        scripts = data.get(self.kind)
        if not isinstance(scripts, list) or not scripts or not all(isinstance(s, str) for s in scripts):
            raise where.error(self.kind, "needs `scripts`, a list of demo scripts, or `routes`, a "
                              "list of route files (names or paths)")
        if (s := _repeat(scripts)) is not None:
            raise where.error(self.kind, f"`{self.kind}` names '{s}' twice (remove the repeat)")
        worlds = data.get("worlds", [None])
        if not isinstance(worlds, list) or not worlds or not all(
                w is None or isinstance(w, str) for w in worlds):
            raise where.error("worlds", "`worlds` is a list of world names or paths")
        if (w := _repeat(worlds)) is not None:
            raise where.error("worlds", f"`worlds` names '{w}' twice (remove the repeat)")
        faults = data.get("faults", [{}])
        if not isinstance(faults, list) or not faults or not all(isinstance(f, dict) for f in faults):
            raise where.error("faults", "`faults` is a list of tables such as {drive = [0, 1.05]}")
        for f in faults:
            for k, v in f.items():
                if k not in FAULT_KEYS:
                    raise where.error("faults", f"unknown fault '{k}' (known: drive, steer)")
                if not (isinstance(v, list) and len(v) == 2 and isinstance(v[0], int) and
                        not isinstance(v[0], bool) and v[0] >= 0 and _number(v[1]) and
                        math.isfinite(v[1])):
                    raise where.error("faults", f"fault {k} is [MODULE, AMOUNT] (a module number "
                                      f"from 0, a finite amount), got {v!r}")
        if (f := _repeat(faults)) is not None:
            raise where.error("faults", f"`faults` gives {f!r} twice (remove the repeat)")
        if "grid" in data and "random" in data:
            raise where.error("random", "give [grid] or [random], not both")
        self.robot = data["robot"]
        self.scripts = scripts
        self.worlds = worlds
        self.faults = faults
        self.base = base
        # the values plan.check loads into the robot: each of a [grid] key, both ends of a range
        self._probes = {}
        self.keys, self.combinations = self._overrides(data, where)
        plot = data.get("plot")
        if plot is not None and not (isinstance(plot, list) and len(plot) == 2 and
                                     all(isinstance(p, str) for p in plot)):
            raise where.error("plot", "`plot` is [X, Y], two column names of results.csv")
        y = "plan_time" if self.kind == "routes" else "twist_rms_error.linear"
        first = "plan_length" if self.kind == "routes" else "sim_seconds"
        self.plot = plot or ([self.keys[0], y] if self.keys else [first, y])
        for name in self.plot:
            if name not in self.columns():
                raise where.error("plot", f"plot: '{name}' is not a column of results.csv "
                                  "(those are the plan's keys and the summary's figures)")

    def columns(self):
        """results.csv's header."""
        if self.kind == "routes":
            return ["run_id", "robot", "route", "world", *self.keys, *PLAN_FIGURES, "error"]
        return ["run_id", "robot", "script", "world", "fault", *self.keys, *FIGURES, "error"]

    def series(self):
        """The columns that tell the plot's lines apart."""
        return ["route", "world"] if self.kind == "routes" else ["script", "world", "fault"]

    def _overrides(self, data, where):
        if "grid" in data:
            grid = _flatten(data["grid"])
            if not grid:
                raise where.error("grid", "[grid] needs at least one key with a list of values")
            for k, values in grid.items():
                if not isinstance(values, list) or not values:
                    raise where.error(k, f"grid key '{k}' needs a non-empty list of values")
                # refused, not merged: a repeat is most likely a typo for another value
                if (v := _repeat(values)) is not None:
                    raise where.error(k, f"grid key '{k}' gives {v!r} twice (each combination "
                                      "is run once: remove the repeat)")
            self._probes = grid
            self._check_count(where, "grid", math.prod(len(v) for v in grid.values()))
            keys = list(grid)
            return keys, [dict(zip(keys, c)) for c in itertools.product(*grid.values())]
        if "random" in data:
            spec = dict(data["random"])
            samples, seed = spec.pop("samples", None), spec.pop("seed", 0)
            if not isinstance(samples, int) or isinstance(samples, bool) or not 1 <= samples <= MAX_RUNS:
                raise where.error("samples", f"[random] needs `samples`, a whole number from 1 to {MAX_RUNS}")
            if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
                raise where.error("seed", "[random] `seed` is a whole number from 0")
            ranges = _flatten(spec)
            if not ranges:
                raise where.error("random", "[random] needs at least one key with [lo, hi]")
            for k, r in ranges.items():
                if not (isinstance(r, list) and len(r) == 2 and
                        all(_number(x) and math.isfinite(x) for x in r) and r[0] <= r[1]):
                    raise where.error(k, f"random key '{k}' needs [lo, hi] with lo <= hi")
            self._probes = ranges
            self._check_count(where, "samples", samples)
            rng = np.random.default_rng(seed)
            keys = list(ranges)
            rows = {}
            for _ in range(samples):
                row = {}
                for k in keys:
                    lo, hi = ranges[k]
                    if isinstance(lo, int) and isinstance(hi, int):
                        row[k] = int(rng.integers(lo, hi, endpoint=True))
                    else:
                        row[k] = float(rng.uniform(lo, hi))
                # a sample drawn again (whole-number ranges) is the same run: kept once
                rows.setdefault(tuple(row.values()), row)
            return keys, list(rows.values())
        return [], [{}]

    def _check_count(self, where, key, combinations):
        runs = len(self.scripts) * len(self.worlds) * len(self.faults) * combinations
        if runs > MAX_RUNS:
            raise where.error(key, f"the plan makes {runs} runs ({len(self.scripts)} scripts x "
                              f"{len(self.worlds)} worlds x {len(self.faults)} faults x "
                              f"{combinations} combinations), more than a study runs "
                              f"({MAX_RUNS}): a coarser grid, or a [random] sample")

    def check(self, omnicaster, asset_dir):
        """What the runs share is checked once, up front: the robot, each script and world loads;
        each value of a [grid] key (both ends of a [random] range), the other keys at their first
        value, is one the robot file takes; each fault is one the robot takes. A problem of a
        combination (wheels that overlap at some offset and radius only) is that run's error,
        recorded in its row."""
        try:
            omnicaster.Robot.load(self.robot_path())
        except ValueError as e:
            raise self._where.error("robot", f"robot: {e}") from None
        folder = os.path.join(asset_dir, "demos" if self.kind == "scripts" else "routes")
        scripts = [_resolve(s, folder, self.base) for s in self.scripts]
        for script in scripts:
            try:
                if self.kind == "scripts":
                    omnicaster.Script.load(script)
                else:
                    omnicaster.plan(script, robot=self.robot_path())
            except ValueError as e:
                raise self._where.error(self.kind, f"{self.kind}: {e}") from None
        for world in self.worlds:
            try:
                if world is not None:
                    omnicaster.World.load(_resolve(world, None, self.base))
            except ValueError as e:
                raise self._where.error("worlds", f"worlds: {e}") from None
        first = {k: values[0] for k, values in self._probes.items()}
        probes = [{**first, k: v} for k, values in self._probes.items() for v in values[1:]]
        for overrides in [first, *probes]:
            try:
                omnicaster.Robot.load(self.robot_path(), overrides)
            except ValueError as e:
                # the loader names a bad override "--set KEY=VALUE" (a value it cannot take as
                # such) or "overrides[KEY]" (a value with no robot-file form); anything else is
                # the combination's problem
                m = re.match(r"(?:--set |overrides\[)([^=\]]+)", str(e))
                if m:
                    raise self._where.error(m.group(1), f"key '{m.group(1)}': {e}") from None
        for fault in self.faults:
            if not fault:
                continue
            try:
                omnicaster.Simulation(scripts[0], robot=self.robot_path(), overrides=first or None,
                                      faults={k: tuple(v) for k, v in fault.items()},
                                      telemetry_every=0)
            except ValueError as e:
                # the binding's own check ("faults[steer]: ...") and the module's existence
                # ("--perturb-steer: module 4 does not exist ...")
                if str(e).startswith(("faults", "--perturb")):
                    raise self._where.error("faults", f"faults: {e}") from None

    def robot_path(self):
        return _resolve(self.robot, None, self.base)

    def runs(self, asset_dir):
        """Every run, in plan order: its columns (the plan's names and values) and the inputs the
        worker needs (paths resolved)."""
        out = []
        if self.kind == "routes":
            for route, world, overrides in itertools.product(self.scripts, self.worlds,
                                                             self.combinations):
                columns = {"robot": self.robot, "route": route, "world": world or "", **overrides}
                inputs = {"robot": self.robot, "route": route, "world": world,
                          "overrides": overrides}
                spec = {"robot": self.robot_path(),
                        "route": _resolve(route, os.path.join(asset_dir, "routes"), self.base),
                        "world": None if world is None else _resolve(world, None, self.base),
                        "overrides": overrides}
                out.append({"run_id": run_id(inputs), "columns": columns, "spec": spec})
            return out
        for script, world, fault, overrides in itertools.product(
                self.scripts, self.worlds, self.faults, self.combinations):
            columns = {"robot": self.robot, "script": script, "world": world or "",
                       "fault": fault_text(fault), **overrides}
            inputs = {"robot": self.robot, "script": script, "world": world, "fault": fault,
                      "overrides": overrides}
            spec = {"robot": self.robot_path(),
                    "script": _resolve(script, os.path.join(asset_dir, "demos"), self.base),
                    "world": None if world is None else _resolve(world, None, self.base),
                    "fault": fault, "overrides": overrides}
            out.append({"run_id": run_id(inputs), "columns": columns, "spec": spec})
        return out


def load_plan(path):
    """Reads and checks the plan at `path`. @raises PlanError naming the file, line and field."""
    try:
        with open(path, "rb") as f:
            raw = f.read()
    except OSError as e:
        raise PlanError(f"{path}: cannot read the plan: {e.strerror}") from None
    text = raw.decode("utf-8", errors="replace")
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        # tomllib ends its message with "(at line L, column C)" or "(at end of document)"
        m = re.fullmatch(r"(.*) \(at line (\d+), column (\d+)\)", str(e))
        if m:
            raise PlanError(f"{path}:{m[2]}: TOML syntax error: {m[1]} (column {m[3]})") from None
        message = str(e).removesuffix(" (at end of document)")
        raise PlanError(f"{path}:{len(text.splitlines()) or 1}: TOML syntax error: {message} "
                        "(at the end)") from None
    return Plan(str(path), text, data, os.path.dirname(os.path.abspath(path)))


def plan_from_dict(data, base=None):
    """A plan given as a dict (the TOML's keys), paths taken from `base` (default: cwd)."""
    return Plan("<plan>", "", data, base or os.getcwd())

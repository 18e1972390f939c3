"""forage from Python: scenarios, runs, benches, figures, and planners written in Python.

The simulation, the planners and the bench are forage's C++ library (the ``_forage``
extension); this module turns what they return into numpy arrays, pandas tables and
matplotlib figures. docs/python.md describes the API.

    import forage
    s = forage.load_scenario("scenarios/thesis/s2-u-shape.yaml")
    r = forage.run(s, planner="swbfo", seed=3)
    r.summary["robots"][0]["status"], r.trajectories["r1"]["x"]
    forage.plot(r)
"""

from __future__ import annotations

import math
import numbers
import os
import tempfile
from typing import Any, Dict, Iterable, Mapping, NamedTuple, Optional, Sequence, Union

import json

import numpy as np

from . import _forage
from ._forage import (  # noqa: F401  (the public names)
    Circle,
    Grid,
    Obstacle,
    Observation,
    PlannerConfig,
    PlannerContext,
    PlanStep,
    Polygon,
    Robot,
    Scale,
    Scenario,
    ScenarioError,
    SensedObstacle,
    VirtualObstacle,
    Wall,
    planners,
)

__all__ = [
    "Circle", "Grid", "Obstacle", "Observation", "Param", "Planner", "PlannerConfig", "PlannerContext",
    "PlanStep", "Polygon", "Result", "Robot", "Scale", "Scenario", "ScenarioError", "SensedObstacle",
    "VirtualObstacle", "Wall", "bench", "load_scenario", "planners", "plot", "register_planner", "run",
]

PathLike = Union[str, "os.PathLike[str]"]


def load_scenario(path: PathLike) -> Scenario:
    """Reads and validates a scenario file. Raises ScenarioError with the CLI's message."""
    scenario = _forage.load_scenario(os.fspath(path))
    scenario.source = os.fspath(path)  # named in the messages of run()'s overrides, as the CLI does
    return scenario


# --- planners written in Python -----------------------------------------------------------


class Planner:
    """The base of a planner written in Python.

    The simulation builds one instance per robot, as ``cls(params, context)``: params is a dict
    of every parameter registered (the scenario's value or the default), context a
    PlannerContext (robot_index, seed, scale, bounds). Each tick it calls
    ``step(observation)``, which returns where to go: a target ``(x, y)``, or a
    ``forage.PlanStep`` (target and max_speed, or wheel_speeds ``(left, right)``; status,
    mode, virtual obstacles). step() may be called from a thread other than the one that
    started the run (a bench), always with the GIL held. ``finished()`` is called once, in the
    tick the robot's run ends (reached, stuck, collided, timed out); step() is not called
    after it. A planner that holds much for planning only may let it go there.
    """

    def __init__(self, params: Mapping[str, float], context: PlannerContext):
        self.params = dict(params)
        self.context = context

    def step(self, observation: Observation):  # pragma: no cover - the subclass's
        raise NotImplementedError(f"{type(self).__name__}.step(observation)")

    def finished(self) -> None:
        """The robot's run has ended: nothing to do by default."""


class Param(NamedTuple):
    """A parameter of a Python planner: its default and admissible range, as `forage params` lists."""

    default: float
    lo: float = -math.inf
    hi: float = math.inf
    lo_open: bool = False
    unit: str = "-"
    doc: str = ""


def register_planner(name: str, cls: type, params: Optional[Mapping[str, Union[float, Param]]] = None,
                     summary: str = "") -> None:
    """Registers a Planner subclass under name, so that run(), bench() and scenario files
    (``planner: {name: ...}``) use it like a built-in. params maps each key to its default or
    to a Param. Raises ScenarioError for a name already taken or malformed, or a bad default."""
    if not (isinstance(cls, type) and issubclass(cls, Planner)):
        raise TypeError(f"register_planner: {cls!r} is not a subclass of forage.Planner")
    table = []
    for key, spec in (params or {}).items():
        if not isinstance(spec, Param):
            spec = Param(float(spec))
        p = _forage._Param()
        p.key, p.value, p.lo, p.hi, p.lo_open, p.unit, p.doc = (
            key, float(spec.default), float(spec.lo), float(spec.hi), spec.lo_open, spec.unit, spec.doc)
        table.append(p)
    _forage._register_planner(name, cls, table, summary or (cls.__doc__ or "").strip().split("\n")[0])


# --- runs ---------------------------------------------------------------------------------

#: The fields of a trajectory, as trajectory.csv has them (mode: the planner's, per tick).
TRAJECTORY_FIELDS = ("t", "x", "y", "yaw", "v_left", "v_right", "mode")


class Result:
    """One run: the scenario as run, each robot's trajectory, the summary and the virtual obstacles.

    trajectories   dict robot name -> numpy structured array (t, x, y, yaw, v_left, v_right, mode)
    summary        dict, what summary.json holds
    virtual_obstacles  structured array (x, y, radius, robot, t), in creation order
    """

    def __init__(self, raw):
        self._raw = raw
        self.scenario: Scenario = raw.scenario
        self.summary: Dict[str, Any] = json.loads(raw.summary_json())
        self.started: float = raw.started    # monotonic clock [s], C++ side of the run
        self.finished: float = raw.finished
        self.trajectories: Dict[str, np.ndarray] = {}
        for i, name in enumerate(raw.robot_names):
            self.trajectories[name] = _structured(raw.trajectory_columns(i))
        vos = raw.virtual_obstacles
        self.virtual_obstacles = np.array(
            [(v.center[0], v.center[1], v.radius, v.robot, v.t) for v in vos],
            dtype=[("x", "f8"), ("y", "f8"), ("radius", "f8"), ("robot", "u4"), ("t", "f8")])

    @property
    def statuses(self) -> Dict[str, str]:
        """Each robot's outcome: reached, stuck, collided, timeout or unreachable."""
        return {r["name"]: r["status"] for r in self.summary["robots"]}

    def trajectory(self, robot: Union[str, int] = 0):
        """One robot's trajectory as a pandas DataFrame."""
        import pandas as pd
        name = list(self.trajectories)[robot] if isinstance(robot, int) else robot
        return pd.DataFrame(self.trajectories[name])

    def frame(self):
        """Every robot's trajectory in one DataFrame, rows and columns as trajectory.csv has them."""
        import pandas as pd
        parts = []
        for name, a in self.trajectories.items():
            df = pd.DataFrame(a)
            df.insert(0, "robot", name)
            df["_k"] = np.arange(len(a))
            parts.append(df)
        out = pd.concat(parts, ignore_index=True).sort_values("_k", kind="stable")
        return out.drop(columns="_k").reset_index(drop=True)

    def violations(self):
        """Breaches of physical validity (bounds, obstacles, step length, slip, turn rate): a list of
        dicts robot, t, what; empty for a valid run, as the conformance tests require."""
        return self._raw.violations()

    def trajectory_csv(self) -> str:
        """trajectory.csv, byte for byte as `forage run` writes it."""
        return self._raw.trajectory_csv()

    def __repr__(self) -> str:
        return f"Result({self.summary['scenario']}, {self.summary['planner']}, seed {self.summary['seed']}: {self.statuses})"


def _structured(cols) -> np.ndarray:
    modes = np.array(cols["modes"] or [""])
    width = max(1, max(len(m) for m in modes))
    out = np.empty(len(cols["t"]), dtype=[(f, "f8") for f in TRAJECTORY_FIELDS[:-1]] + [("mode", f"U{width}")])
    for f in TRAJECTORY_FIELDS[:-1]:
        out[f] = cols[f]
    out["mode"] = modes[cols["mode_code"]]
    return out


def run(scenario: Union[Scenario, PathLike], planner: Optional[str] = None, seed: Optional[int] = None,
        params: Optional[Mapping[str, float]] = None, share: Optional[bool] = None,
        sensor: Optional[str] = None, record_every: Optional[int] = None, threads: int = 1) -> Result:
    """Runs a scenario (a Scenario or a file) with, optionally, another planner, seed, planner
    parameters over the scenario's, sharing on/off, or another sensor (a spec as `--sensor`
    takes it: "omni", "lidar[fov=4.71,rays=720,noise=0.01]"); as `forage run` does, which keeps
    every tick unless a swarm is so large that its trajectory would pass 4 million samples (then
    every n-th tick, the least n that fits, and each robot's start and end). record_every: keep
    every n-th tick instead (0: each robot's start and end alone), as `--record-every`.
    threads: workers for the robots' steps, 0 for one per core; the result is the same for any
    number (with more than one, summary's cpu_seconds is the process's). The GIL is released
    while it runs. Raises ScenarioError for bad input, ValueError for a bad record_every or
    threads."""
    _check_count("record_every", record_every, 1000000000, none_ok=True)
    _check_count("threads", threads, 1024)
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    source = getattr(scenario, "source", None) or f"<scenario {scenario.name}>"
    overrides = [(k, float(v)) for k, v in (params or {}).items()]
    return Result(_forage._run(scenario, planner or "", seed, overrides, share, sensor or "", source,
                               None if record_every is None else int(record_every), int(threads)))


def _check_count(name: str, value, most: int, none_ok: bool = False) -> None:
    """value must be an int from 0 to most (or None, when none_ok): a bool, a float or a string
    is not one."""
    if value is None and none_ok:
        return
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or not 0 <= value <= most:
        raise ValueError(f"{name}: must be an integer from 0 to {most}, got {value!r}")


# --- the bench ----------------------------------------------------------------------------

_RUNS_TEXT_COLUMNS = {"scenario": str, "planner": str, "robot": str, "status": str, "sensor": str}


def read_runs(path: PathLike):
    """A bench's runs.csv as a DataFrame (docs/bench.md); blank cells are NaN."""
    import pandas as pd
    return pd.read_csv(path, dtype=_RUNS_TEXT_COLUMNS)


def bench(scenarios: Union[PathLike, Sequence[PathLike]], planners: Optional[Sequence[str]] = None,
          seeds: Union[str, Iterable[int]] = "1-10", threads: int = 0, out: Optional[PathLike] = None,
          shard: str = "0/1", sensor: Optional[str] = None):
    """Runs every scenario x planner x seed in parallel, as `forage bench` does, and returns
    runs.csv as a DataFrame. scenarios: files or directories of *.yaml. planners: names or
    variants ``"swbfo[memory=0]"``; default every planner. seeds: "1-100", "1,3,7" or ints.
    sensor: every scenario's sensor replaced by this spec, as `--sensor`; default the files'.
    out: the bench directory (runs.csv, report.md, success.svg/png; an existing one is
    resumed); default a temporary one. The GIL is released while it runs. The frame's attrs
    hold the bench's counts (combinations, recorded, ran, rows, seconds)."""
    if isinstance(scenarios, (str, os.PathLike)):
        scenarios = [scenarios]
    paths = [os.fspath(p) for p in scenarios]
    names = list(planners) if planners is not None else _forage.planners()
    seed_arg = seeds if isinstance(seeds, str) else [int(s) for s in seeds]
    command = f"forage.bench({paths!r}, planners={names!r}, seeds={seeds!r})"
    def go(directory):
        done = _forage._bench(paths, names, seed_arg, threads, directory, shard, sensor or "", command)
        frame = read_runs(os.path.join(directory, "runs.csv"))
        # combinations, recorded, ran, rows, seconds; started and finished on the monotonic clock.
        frame.attrs.update(done)
        return frame

    if out is not None:
        return go(os.fspath(out))
    with tempfile.TemporaryDirectory(prefix="forage-bench-") as tmp:
        return go(tmp)


# --- figures ------------------------------------------------------------------------------


def plot(result: Union[Result, Scenario], ax=None, show_virtual: bool = True):
    """Draws the map of a run with matplotlib: bounds, obstacles where they start, each robot's
    path, start and goal (with the goal tolerance), and the virtual obstacles. A Scenario alone
    draws the map. Returns the Axes (a new figure's when ax is None)."""
    from ._plot import plot_map
    return plot_map(result, ax=ax, show_virtual=show_virtual)

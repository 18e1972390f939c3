"""Planners written in Python: registered, then run by the simulation and the bench like a
built-in, with their parameters validated as the built-ins' are."""

import math
import threading

import numpy as np
import pytest

import forage


class Straight(forage.Planner):
    """Straight at the goal: no sensing, so it reaches an open field's goal and nothing else."""

    def step(self, obs):
        gx, gy = obs.goal
        x, y = obs.position
        d = math.hypot(gx - x, gy - y)
        look = self.params["lookahead"]
        if d <= look:
            return obs.goal
        return forage.PlanStep(target=(x + (gx - x) * look / d, y + (gy - y) * look / d),
                               max_speed=self.params["speed_fraction"] * self.context.scale.max_speed,
                               mode="straight")


class Wheels(forage.Planner):
    """Drives the wheels itself: equal speeds while facing the goal, else turns on the spot."""

    def step(self, obs):
        gx, gy = obs.goal
        x, y = obs.position
        err = math.atan2(gy - y, gx - x) - obs.yaw
        err = math.atan2(math.sin(err), math.cos(err))
        v = self.context.scale.max_speed
        if abs(err) > 0.05:
            turn = math.copysign(min(v, 4.0 * abs(err)), err)
            return forage.PlanStep(wheel_speeds=(-turn, turn), mode="turn")
        return forage.PlanStep(wheel_speeds=(v, v), mode="drive")


forage.register_planner("py-straight", Straight,
                        params={"speed_fraction": forage.Param(1.0, 0.0, 1.0, lo_open=True, doc="share of top speed"),
                                "lookahead": forage.Param(2.0, 0.0, lo_open=True, unit="m")})
forage.register_planner("py-wheels", Wheels)


def test_registered_planners_are_listed_after_the_builtins():
    names = forage.planners()
    assert names[:5] == ["apf", "bfo", "swbfo", "bug2", "tangentbug"]
    assert "py-straight" in names and "py-wheels" in names


def test_a_python_planner_reaches_the_open_field_goal(open_field):
    r = forage.run(open_field, planner="py-straight", seed=1)
    assert r.statuses == {"r1": "reached"}
    assert set(r.trajectories["r1"]["mode"]) == {"start", "straight"}
    # Straight at the goal: the path is the straight line, within the turn at the start.
    length = r.summary["robots"][0]["path_length"]
    assert length == pytest.approx(math.hypot(40, 40) - 4 * open_field.robot.radius, rel=0.02)
    assert r.violations() == []


def test_wheel_speeds_drive_the_robot_within_its_limits(open_field):
    open_field.robots[0].yaw = math.pi  # facing away: it must turn first
    r = forage.run(open_field, planner="py-wheels")
    assert r.statuses == {"r1": "reached"}
    a = r.trajectories["r1"]
    assert "turn" in set(a["mode"]) and "drive" in set(a["mode"])
    assert np.all(np.abs(a["v_left"]) <= open_field.robot.max_wheel_speed + 1e-12)
    # The acceleration limit applies to commanded wheel speeds too.
    dv = np.abs(np.diff(a["v_left"])) / open_field.sim.dt
    assert dv.max() <= open_field.robot.max_wheel_accel + 1e-9
    assert r.violations() == []


def test_parameters_are_validated_like_a_builtins(open_field):
    r = forage.run(open_field, planner="py-straight", params={"speed_fraction": 0.5})
    assert r.statuses == {"r1": "reached"}
    assert np.max(0.5 * (r.trajectories["r1"]["v_left"] + r.trajectories["r1"]["v_right"])) <= 1.0 + 1e-9
    with pytest.raises(forage.ScenarioError, match=r"params.speed_fraction: must be > 0 and <= 1, got 2"):
        forage.run(open_field, planner="py-straight", params={"speed_fraction": 2.0})
    with pytest.raises(forage.ScenarioError, match=r"unknown parameter 'gain' for planner 'py-straight' "
                                                   r"\(known: speed_fraction, lookahead\)"):
        forage.run(open_field, planner="py-straight", params={"gain": 1.0})


def test_a_scenario_file_names_a_python_planner(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text("name: f\nbounds: [-30, -30, 30, 30]\ngoal: [20, 0]\nrobots:\n  - {name: a, start: [-20, 0]}\n"
                    "planner: {name: py-straight, lookahead: 1.5}\n")
    s = forage.load_scenario(path)
    assert s.planner.name == "py-straight"
    assert forage.run(s).statuses == {"a": "reached"}


def test_the_bench_runs_a_python_planner_on_its_threads(open_field, tmp_path):
    path = tmp_path / "open-field.yaml"
    path.write_text(open_field.to_yaml())
    df = forage.bench([path], planners=["py-straight", "py-wheels", "apf"], seeds="1-4", threads=2)
    assert len(df) == 12
    assert (df["status"] == "reached").all()
    # Seed-independent planners: every seed the same path.
    for p in ("py-straight", "py-wheels"):
        assert df[df["planner"] == p]["path_length"].nunique() == 1


def test_a_swarm_of_python_planners_runs_on_many_threads(thesis):
    # Each robot's planner instance is stepped by whichever worker has it, under the GIL: the
    # same trajectories as on one thread, and an exception in step() still reaches the caller.
    path = thesis / "swarm-sharing.yaml"
    one = forage.run(path, planner="py-wheels", seed=2)
    assert len(one.statuses) == 6
    assert forage.run(path, planner="py-wheels", seed=2, threads=2).trajectory_csv() == one.trajectory_csv()
    with pytest.raises(RuntimeError, match="no step today"):
        forage.run(path, planner="py-fails", threads=2)


class Fails(forage.Planner):
    def step(self, obs):
        raise RuntimeError("no step today")


forage.register_planner("py-fails", Fails)


class Ctor(forage.Planner):
    instances = 0
    lock = threading.Lock()

    def __init__(self, params, context):
        super().__init__(params, context)
        with Ctor.lock:
            Ctor.instances += 1

    def step(self, obs):
        return obs.goal


forage.register_planner("py-count", Ctor)


def test_one_instance_per_robot_with_its_context(thesis):
    Ctor.instances = 0
    r = forage.run(thesis / "swarm-sharing.yaml", planner="py-count")
    assert Ctor.instances == 6
    assert len(r.trajectories) == 6


class Finishes(forage.Planner):
    """Straight at the goal; logs its steps and the call of finished()."""

    log = {}

    def __init__(self, params, context):
        super().__init__(params, context)
        self.last_step = None
        self.done = 0
        self.steps_after = 0

    def step(self, obs):
        self.last_step = obs.t
        if self.done:
            self.steps_after += 1
        return obs.goal

    def finished(self):
        self.done += 1
        Finishes.log[self.context.robot_index] = self


forage.register_planner("py-finishes", Finishes)


def test_a_python_planner_is_told_once_when_its_run_ends(thesis):
    Finishes.log = {}
    r = forage.run(thesis / "swarm-sharing.yaml", planner="py-finishes", threads=2)
    robots = r.summary["robots"]
    assert sorted(Finishes.log) == list(range(len(robots)))
    dt = forage.load_scenario(thesis / "swarm-sharing.yaml").sim.dt
    for i, robot in enumerate(robots):
        p = Finishes.log[i]
        assert p.done == 1 and p.steps_after == 0, robot["name"]
        # In the tick that ended it: its last step was planned a tick before its end.
        assert p.last_step == pytest.approx(robot["time"] - dt, abs=1e-9), robot["name"]


class Raises(forage.Planner):
    def step(self, obs):
        if obs.t > 1.0:
            raise ZeroDivisionError("planner failed at t > 1")
        return obs.goal


class BadReturn(forage.Planner):
    def step(self, obs):
        return "north"


class NotFinite(forage.Planner):
    def step(self, obs):
        return (float("nan"), 0.0)


class BadMode(forage.Planner):
    def step(self, obs):
        return forage.PlanStep(target=obs.goal, mode="a,b")


forage.register_planner("py-raises", Raises)
forage.register_planner("py-bad-return", BadReturn)
forage.register_planner("py-nan", NotFinite)
forage.register_planner("py-bad-mode", BadMode)


def test_errors_in_a_python_planner_come_back_as_python_exceptions(open_field, tmp_path):
    with pytest.raises(ZeroDivisionError, match="planner failed at t > 1"):
        forage.run(open_field, planner="py-raises")
    with pytest.raises(TypeError, match=r"step\(\) must return a target \(x, y\) or a forage.PlanStep, got str"):
        forage.run(open_field, planner="py-bad-return")
    with pytest.raises(ValueError, match="the target step\\(\\) returned is not finite"):
        forage.run(open_field, planner="py-nan")
    with pytest.raises(ValueError, match="PlanStep.mode must be 1 to 32 of"):
        forage.run(open_field, planner="py-bad-mode")
    # From the bench's worker threads too.
    path = tmp_path / "open-field.yaml"
    path.write_text(open_field.to_yaml())
    with pytest.raises(ZeroDivisionError):
        forage.bench([path], planners=["py-raises"], seeds="1-3", threads=2)
    # And the interpreter goes on: a good run afterwards.
    assert forage.run(open_field, planner="py-straight").statuses == {"r1": "reached"}


def test_registration_refuses_what_the_registry_refuses():
    with pytest.raises(forage.ScenarioError, match="planner 'swbfo' is already registered"):
        forage.register_planner("swbfo", Straight)
    with pytest.raises(forage.ScenarioError, match=r"a planner name must be 1 to 64 of \[A-Za-z0-9_-\]"):
        forage.register_planner("a,b", Straight)
    with pytest.raises(TypeError, match="not a subclass of forage.Planner"):
        forage.register_planner("py-object", object)
    with pytest.raises(forage.ScenarioError, match="planner.gain: must be >= 0, got -1"):
        forage.register_planner("py-bad-default", Straight, params={"gain": forage.Param(-1.0, 0.0)})

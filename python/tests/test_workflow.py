"""The user workflow from Python: load or parse a scenario, edit it, run it, read the
trajectories as numpy arrays and DataFrames, bench, plot."""

import math

import numpy as np
import pandas as pd
import pytest

import forage


def test_load_and_edit_a_scenario(thesis):
    s = forage.load_scenario(thesis / "s1-one-static.yaml")
    assert s.name == "s1-one-static"
    assert s.bounds == ((-100.0, -100.0), (100.0, 100.0))
    assert s.goal == (-20.0, 90.0)
    assert [r.name for r in s.robots] == ["r1"]
    assert s.planner.name == "swbfo"
    assert s.planner["margin"] == 0.5
    # Lists and nested structs edit the scenario itself.
    s.robots.append(forage.Robot("r2", (40.0, -90.0)))
    s.obstacles.append(forage.Obstacle(forage.Circle((30.0, 0.0), 3.0)))
    s.obstacles[0].shape = forage.Circle((0.0, 40.0), 5.0)
    s.robot.radius = 0.4
    s.planner["margin"] = 0.3
    s.planner.params = {**s.planner.params, "memory": 0.0}
    s.sim.seed = 9
    assert len(s.robots) == 2 and s.robots[1].start == (40.0, -90.0)
    assert len(s.obstacles) == 2 and s.obstacles[0].shape.center == (0.0, 40.0)
    assert s.robot.radius == 0.4 and s.planner["margin"] == 0.3 and s.planner["memory"] == 0.0
    s.validate()
    # What the YAML writer makes of the edits reads back as the same scenario.
    back = forage.Scenario.from_yaml(s.to_yaml())
    assert back.to_yaml() == s.to_yaml()
    assert [r.name for r in back.robots] == ["r1", "r2"] and back.robot.radius == 0.4
    assert back.planner.params == s.planner.params


def test_an_edited_scenario_runs_as_edited(open_field):
    open_field.robots.append(forage.Robot("r2", (20.0, -20.0), goal=(20.0, 10.0)))
    r = forage.run(open_field, planner="apf", seed=2)
    assert list(r.trajectories) == ["r1", "r2"]
    assert r.statuses == {"r1": "reached", "r2": "reached"}
    end = r.trajectories["r2"][-1]
    assert math.hypot(end["x"] - 20.0, end["y"] - 10.0) <= 4.0 * open_field.robot.radius + 1e-9


def test_run_returns_arrays_frames_summary_and_virtual_obstacles(thesis):
    r = forage.run(thesis / "swarm-sharing.yaml", planner="swbfo", seed=1)
    assert r.summary["scenario"] == "swarm-sharing" and r.summary["planner"] == "swbfo" and r.summary["seed"] == 1
    assert [x["name"] for x in r.summary["robots"]] == ["r1", "r2", "r3", "r4", "r5", "r6"]
    a = r.trajectories["r1"]
    assert a.dtype.names == ("t", "x", "y", "yaw", "v_left", "v_right", "mode")
    assert a["t"][0] == 0.0 and a["mode"][0] == "start"
    assert np.all(np.diff(a["t"]) > 0)
    # path_length in the summary is the sum of the steps of the trajectory (every tick is kept).
    steps = np.hypot(np.diff(a["x"]), np.diff(a["y"]))
    assert r.summary["robots"][0]["path_length"] == pytest.approx(steps.sum(), abs=1e-5)
    df = r.trajectory("r1")
    assert isinstance(df, pd.DataFrame) and list(df.columns) == list(a.dtype.names) and len(df) == len(a)
    assert set(df["mode"]) - {"start"}  # the planner's own modes are there too
    frame = r.frame()
    assert list(frame.columns) == ["robot", "t", "x", "y", "yaw", "v_left", "v_right", "mode"]
    assert len(frame) == sum(len(t) for t in r.trajectories.values())
    # The swarm made virtual obstacles, the summary counts them, and they come back as an array.
    vo = r.virtual_obstacles
    assert len(vo) > 0 and len(vo) == len(r.summary["virtual_obstacles"])
    assert vo.dtype.names == ("x", "y", "radius", "robot", "t") and np.all(vo["radius"] > 0)
    assert r.violations() == []


def test_run_overrides_seed_planner_and_params(thesis):
    path = thesis / "s1-one-static.yaml"
    a = forage.run(path, seed=4)
    b = forage.run(path, seed=4)
    c = forage.run(path, seed=5)
    assert np.array_equal(a.trajectories["r1"], b.trajectories["r1"])  # deterministic
    assert not np.array_equal(a.trajectories["r1"], c.trajectories["r1"])
    d = forage.run(path, planner="apf", params={"k_att": 2.0})
    assert d.summary["planner"] == "apf" and d.scenario.planner["k_att"] == 2.0


def test_bench_returns_runs_csv_as_a_frame(thesis, tmp_path):
    df = forage.bench([thesis / "s1-one-static.yaml", thesis / "s1-three.yaml"], planners=["apf", "swbfo"],
                      seeds="1-2", threads=2, out=tmp_path / "b")
    assert len(df) == 2 * 2 * 2
    assert list(df.columns[:5]) == ["scenario", "planner", "seed", "robot", "status"]
    assert set(df["planner"]) == {"apf", "swbfo"} and set(df["seed"]) == {1, 2}
    assert df.equals(forage.read_runs(tmp_path / "b" / "runs.csv"))
    assert (tmp_path / "b" / "report.md").exists()
    reached = df[df["status"] == "reached"]
    assert len(reached) > 0 and (reached["length_ratio"] >= 1.0 - 1e-9).all()
    # Without out, a temporary directory, and the same rows but for the CPU time.
    again = forage.bench([thesis / "s1-one-static.yaml", thesis / "s1-three.yaml"], planners=["apf", "swbfo"],
                         seeds=[1, 2])
    cols = [c for c in df.columns if c != "cpu_seconds"]
    key = ["scenario", "planner", "seed", "robot"]  # rows come in the order the runs ended
    pd.testing.assert_frame_equal(df[cols].sort_values(key, ignore_index=True),
                                  again[cols].sort_values(key, ignore_index=True))


def test_plot_draws_map_paths_and_goal(thesis, tmp_path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    r = forage.run(thesis / "s2-l-shape.yaml", seed=1)
    ax = forage.plot(r)
    lines = [l for l in ax.get_lines() if l.get_label().startswith("r1")]
    assert len(lines) == 1
    assert np.array_equal(lines[0].get_xdata(), r.trajectories["r1"]["x"])
    assert len(ax.patches) > 3  # bounds, the L-shaped wall's pieces, goal, robot
    assert ax.get_xlim() == (-100.0, 100.0)
    ax.figure.savefig(tmp_path / "map.png")
    assert (tmp_path / "map.png").stat().st_size > 1000
    # Into an axes of the caller's; a scenario alone draws its map.
    fig, axes = plt.subplots(1, 2)
    assert forage.plot(r, ax=axes[0]) is axes[0]
    assert forage.plot(r.scenario, ax=axes[1]) is axes[1]
    plt.close("all")


def test_plot_draws_an_occupancy_grid(thesis):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = forage.load_scenario(thesis.parent / "maps" / "depot-fleet.yaml")
    grid = s.obstacles[0].shape
    assert isinstance(grid, forage.Grid)
    assert grid.blocked.shape == (grid.height, grid.width) and 0 < grid.blocked.sum() < grid.blocked.size
    ax = forage.plot(s)
    (image,) = ax.get_images()
    assert image.get_array().shape == (grid.height, grid.width)
    plt.close("all")

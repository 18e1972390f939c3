"""A run from Python and `forage run` of the same scenario and seed give the same trajectory."""

import json

import pandas as pd
import pytest

import forage


@pytest.mark.parametrize("scenario,planner,seed", [("swarm-sharing", "swbfo", 3), ("s2-u-shape", "bug2", 1),
                                                   ("s1-one-moving", "bfo", 7)])
def test_arrays_equal_the_clis_trajectory_csv(thesis, forage_cli, tmp_path, scenario, planner, seed):
    path = thesis / f"{scenario}.yaml"
    out = tmp_path / "run"
    done = forage_cli("run", path, "--planner", planner, "--seed", seed, "--out", out)
    assert done.returncode == 0, done.stderr
    csv_text = (out / "trajectory.csv").read_text()
    r = forage.run(path, planner=planner, seed=seed)

    # Every value of every array, printed as the CSV prints it (6 decimals), is the CSV's.
    csv = pd.read_csv(out / "trajectory.csv", dtype=str, keep_default_na=False)
    for name, a in r.trajectories.items():
        rows = csv[csv["robot"] == name]
        assert len(rows) == len(a), name
        for field in ("t", "x", "y", "yaw", "v_left", "v_right"):
            assert [f"{v:.6f}" for v in a[field]] == list(rows[field]), (name, field)
        assert list(a["mode"]) == list(rows["mode"]), name
    # And the writer's text, from the same trace, is the file byte for byte.
    assert r.trajectory_csv() == csv_text

    summary = json.loads((out / "summary.json").read_text())
    mine = dict(r.summary)
    assert mine["command"] == "python: forage.run"
    for run_specific in ("cpu_seconds", "command"):
        summary.pop(run_specific, None)
        mine.pop(run_specific, None)
    assert mine == summary


def test_a_sensor_override_is_the_clis(thesis, forage_cli, tmp_path):
    # --sensor and sensor= go through the same override: the same lidar run, and its provenance.
    path = thesis / "s2-u-shape.yaml"
    spec = "lidar[fov=4.71,rays=180,noise=0.02]"
    out = tmp_path / "run"
    done = forage_cli("run", path, "--sensor", spec, "--out", out)
    assert done.returncode == 0, done.stderr
    r = forage.run(path, sensor=spec)
    assert r.trajectory_csv() == (out / "trajectory.csv").read_text()
    assert r.trajectory_csv() != forage.run(path).trajectory_csv()
    assert json.loads((out / "summary.json").read_text())["sensor"]["spec"] == spec
    assert r.summary["sensor"]["spec"] == spec
    with pytest.raises(forage.ScenarioError, match=r"^sensor fov: must be a finite number, got 'x'$"):
        forage.run(path, sensor="lidar[fov=x]")


def test_threads_and_record_every_are_the_clis(thesis, forage_cli, tmp_path):
    # threads= changes no byte; record_every= thins the trajectory as --record-every does.
    path = thesis / "swarm-sharing.yaml"
    one = forage.run(path)
    assert forage.run(path, threads=2).trajectory_csv() == one.trajectory_csv()
    assert forage.run(path, threads=0).trajectory_csv() == one.trajectory_csv()
    out = tmp_path / "thin"
    done = forage_cli("run", path, "--record-every", 10, "--threads", 1, "--out", out)
    assert done.returncode == 0, done.stderr
    thin = forage.run(path, record_every=10)
    assert thin.trajectory_csv() == (out / "trajectory.csv").read_text()
    rows = lambda r: sum(len(a) for a in r.trajectories.values())
    assert rows(thin) < rows(one) / 5
    ends = forage.run(path, record_every=0)
    assert all(len(a) == 2 for a in ends.trajectories.values())
    # The measures are counted at every tick whatever is kept.
    for r in (thin, ends):
        assert [x["path_length"] for x in r.summary["robots"]] == [x["path_length"] for x in one.summary["robots"]]
    for name, bad in (("threads", -1), ("threads", 1025), ("threads", 1.5), ("threads", True),
                      ("record_every", -1), ("record_every", "3"), ("record_every", 10**10)):
        with pytest.raises(ValueError, match=rf"^{name}: must be an integer from 0 to "):
            forage.run(path, **{name: bad})

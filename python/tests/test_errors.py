"""Bad input raises forage.ScenarioError with the line the CLI prints, and nothing crashes."""

import pytest

import forage

def with_registered(line):
    """The CLI's 'unknown planner' line as this process says it: with the planners that other
    tests of the process have registered."""
    extra = forage.planners()[5:]
    return line[:-1] + "".join(", " + p for p in extra) + ")"


BAD = {
    "negative-radius": "name: x\nbounds: [0, 0, 10, 10]\ngoal: [9, 9]\nrobots:\n  - {name: a, start: [1, 1]}\n"
                       "obstacles:\n  - {type: circle, center: [5, 5], radius: -1}\n",
    "bad-yaml": "name: x\nbounds: [0, 0, 10\n",
    "unknown-planner": "name: x\nbounds: [0, 0, 10, 10]\ngoal: [9, 9]\nrobots:\n  - {name: a, start: [1, 1]}\n"
                       "planner: {name: nope}\n",
    "bad-param": "name: x\nbounds: [0, 0, 10, 10]\ngoal: [9, 9]\nrobots:\n  - {name: a, start: [1, 1]}\n"
                 "planner: {name: apf, k_att: -1}\n",
    "start-outside": "name: x\nbounds: [0, 0, 10, 10]\ngoal: [9, 9]\nrobots:\n  - {name: a, start: [11, 1]}\n",
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_the_message_is_the_clis(forage_cli, tmp_path, case):
    path = tmp_path / f"{case}.yaml"
    path.write_text(BAD[case])
    done = forage_cli("run", path, "--out", tmp_path / "out")
    assert done.returncode == 2
    cli_line = done.stderr.strip()
    assert "\n" not in cli_line
    if case == "unknown-planner":
        cli_line = with_registered(cli_line)
    with pytest.raises(forage.ScenarioError) as e:
        forage.load_scenario(path)
    assert str(e.value) == cli_line
    with pytest.raises(forage.ScenarioError) as e:
        forage.run(str(path))
    assert str(e.value) == cli_line
    with pytest.raises(forage.ScenarioError) as e:
        forage.Scenario.from_yaml(BAD[case], str(path))
    assert str(e.value) == cli_line
    assert isinstance(e.value, ValueError)


def test_a_missing_file(forage_cli, tmp_path):
    done = forage_cli("run", tmp_path / "none.yaml")
    with pytest.raises(forage.ScenarioError) as e:
        forage.load_scenario(tmp_path / "none.yaml")
    assert str(e.value) == done.stderr.strip()


def test_overrides_and_edits_are_checked_before_the_run(thesis, forage_cli, tmp_path):
    path = thesis / "s1-one-static.yaml"
    with pytest.raises(forage.ScenarioError) as e:
        forage.run(path, planner="nope")
    done = forage_cli("run", path, "--planner", "nope", "--out", tmp_path / "o")
    # The CLI names its flag, Python its argument; the rest of the line is the same.
    assert str(e.value) == with_registered(done.stderr.strip().replace("--planner", "planner"))
    with pytest.raises(forage.ScenarioError, match=r"s1-one-static.yaml: params.k_att: must be > 0"):
        forage.run(path, planner="apf", params={"k_att": 0.0})
    s = forage.load_scenario(path)
    s.robots[0].start = (500.0, 0.0)
    with pytest.raises(forage.ScenarioError, match=r"robots\[0\].start") as e:
        forage.run(s)
    assert e.value.field == "robots[0].start"
    s = forage.load_scenario(path)
    s.sim.dt = -1.0
    with pytest.raises(forage.ScenarioError, match=r"sim.dt"):
        s.validate()


def test_wrong_types_are_type_errors_not_crashes(open_field):
    with pytest.raises(TypeError):
        forage.Robot("r", (1.0, 2.0, 3.0))
    with pytest.raises(TypeError):
        open_field.robots[0].start = "here"
    with pytest.raises(IndexError):
        open_field.robots[5]
    with pytest.raises(KeyError):
        open_field.planner["nothing"]
    with pytest.raises(forage.ScenarioError, match="--seeds"):
        forage.bench([], seeds="5-1")

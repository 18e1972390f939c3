"""Shared fixtures of the forage Python tests. ctest runs them with PYTHONPATH=build/python,
FORAGE_SOURCE_DIR (the source tree) and FORAGE_BINARY (the CLI, for the comparisons)."""

import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("FORAGE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
THESIS = SOURCE / "scenarios" / "thesis"


@pytest.fixture
def thesis():
    return THESIS


@pytest.fixture
def forage_cli():
    """Runs the forage CLI; returns the CompletedProcess."""
    binary = os.environ.get("FORAGE_BINARY")
    if not binary:
        pytest.skip("FORAGE_BINARY is not set (ctest sets it when the CLI is built)")

    def call(*args):
        return subprocess.run([binary, *map(str, args)], capture_output=True, text=True, timeout=300)

    return call


OPEN_FIELD = """
name: open-field
bounds: [-30, -30, 30, 30]
goal: [20, 20]
robots:
  - {name: r1, start: [-20, -20]}
"""


@pytest.fixture
def open_field():
    import forage
    return forage.Scenario.from_yaml(OPEN_FIELD, "open-field.yaml")

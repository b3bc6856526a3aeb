"""Shared fixtures of the binding tests: the source tree (maps, robots) and the fourws CLI the
results are compared with. CTest sets FOURWS_SOURCE_DIR, FOURWS_CLI and PYTHONPATH."""

import json
import os
import pathlib
import subprocess

import pytest

import fourws

SOURCE_DIR = pathlib.Path(os.environ.get("FOURWS_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
CLI = pathlib.Path(os.environ.get("FOURWS_CLI", SOURCE_DIR / "build" / "src" / "cli" / "fourws"))


@pytest.fixture
def geom():
    return fourws.RobotGeometry.paper()


@pytest.fixture
def source_dir():
    return SOURCE_DIR


def run_cli(*args, stdin=None):
    """Runs the fourws CLI; fails the test (never skips) when it is missing."""
    assert CLI.exists(), f"the fourws CLI is missing at {CLI} (build the fourws target)"
    return subprocess.run([str(CLI), *args], input=stdin, capture_output=True, text=True,
                          check=False)


def cli_maneuver(requests):
    """`fourws maneuver` on a list of request dicts: the response dicts, in order."""
    out = run_cli("maneuver", stdin="".join(json.dumps(r) + "\n" for r in requests))
    return [json.loads(line) for line in out.stdout.splitlines()]

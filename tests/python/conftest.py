"""Shared fixtures of the Python suite (CTest runs it with PYTHONPATH=build/python).

ETALON_COMMAND: the etalon command of the same build; ETALON_SOURCE: the source tree."""
import csv
import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest


@pytest.fixture(scope="session")
def command():
    path = os.environ.get("ETALON_COMMAND")
    if not path or not os.access(path, os.X_OK):
        pytest.fail("ETALON_COMMAND must name the etalon command of this build")
    return path


@pytest.fixture(scope="session")
def source():
    return pathlib.Path(os.environ.get("ETALON_SOURCE", pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def run_command(command):
    """Runs `etalon ARGS...`; returns (exit status, stdout, stderr)."""
    def run(*args, check=None):
        p = subprocess.run([command, *map(str, args)], capture_output=True, text=True)
        if check is not None and p.returncode != check:
            pytest.fail(f"etalon {' '.join(map(str, args))} exited {p.returncode}, not {check}:\n{p.stdout}\n{p.stderr}")
        return p.returncode, p.stdout, p.stderr
    return run


def command_message(stderr):
    """The refusal `etalon` printed ("etalon: MESSAGE" on its last line of stderr)."""
    lines = [l for l in stderr.splitlines() if l.startswith("etalon: ")]
    assert lines, f"no 'etalon: ' line in {stderr!r}"
    return lines[-1][len("etalon: "):]


def read_csv_columns(path):
    """A CSV as {column: list of its text cells}."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: [r[i] for r in body] for i, name in enumerate(header)}


def as_float(cells):
    return np.array([float(c) if c != "" else math.nan for c in cells])


def without_timing(summary):
    s = dict(summary)
    s.pop("timing", None)
    return s


def load_json(path):
    with open(path) as f:
        return json.load(f)

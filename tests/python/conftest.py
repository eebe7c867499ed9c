"""Shared fixtures of the Python module's tests: the built program, to compare against, and the
bundled models.

Run by ctest (Python.pytest), which sets PYTHONPATH to build/python and HOLDFAST_CLI to the
program; by hand:

    PYTHONPATH=build/python HOLDFAST_CLI=build/holdfast /usr/bin/python3 -m pytest -q tests/python
"""

import glob
import json
import os
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATASETS = os.environ.get("HOLDFAST_DATASETS", os.path.join(ROOT, "datasets"))
BAD_INPUT = os.path.join(ROOT, "tests", "bad-input")

# Every bundled model, by absolute path: the CLI prints the path as typed, and both sides get
# the same text.
MODELS = sorted(glob.glob(os.path.join(DATASETS, "*.xy")) + glob.glob(os.path.join(DATASETS, "*.off")))


def model_id(path):
    return os.path.basename(path)


def cli_path():
    path = os.environ.get("HOLDFAST_CLI") or os.path.join(ROOT, "build", "holdfast")
    return path if os.path.exists(path) else None


@pytest.fixture(scope="session")
def cli():
    """run(*args, status=0) -> the JSON the program prints with --json, exiting with `status`
    (check exits 1 when the Q1 it checks is wrong, and still prints its result)."""
    path = cli_path()
    if path is None:
        pytest.skip("the holdfast program is not built (set HOLDFAST_CLI)")

    def run(*args, status=0):
        done = subprocess.run([path, *map(str, args), "--json"], capture_output=True, text=True, timeout=120)
        assert done.returncode == status, done.stderr
        return json.loads(done.stdout)

    return run


@pytest.fixture(scope="session")
def cli_lines():
    """run(*args) -> the JSON Lines the program prints with --json (evaluate --sets)."""
    path = cli_path()
    if path is None:
        pytest.skip("the holdfast program is not built (set HOLDFAST_CLI)")

    def run(*args):
        done = subprocess.run([path, *map(str, args), "--json"], capture_output=True, text=True, timeout=120)
        assert done.returncode == 0, done.stderr
        return [json.loads(line) for line in done.stdout.splitlines() if line.strip()]

    return run


@pytest.fixture(scope="session")
def cli_error():
    """run(*args) -> the one line the program prints on standard error, refusing the arguments
    with exit status 2, without its "holdfast: " (what Python's exception says)."""
    path = cli_path()
    if path is None:
        pytest.skip("the holdfast program is not built (set HOLDFAST_CLI)")

    def run(*args):
        done = subprocess.run([path, *map(str, args)], capture_output=True, text=True, timeout=60)
        assert done.returncode == 2, (done.returncode, done.stderr)
        lines = done.stderr.strip().splitlines()
        assert len(lines) == 1, done.stderr
        assert lines[0].startswith("holdfast: ")
        return lines[0][len("holdfast: "):]

    return run


TIMINGS = {"seconds"}


def without_timings(value):
    """The value with every timing removed (seconds of a result, of its runs and of its trace
    points): what differs between two runs of the same search."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if k not in TIMINGS}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def python_json(result):
    """A module result as the CLI's JSON: without contacts_array (the module's addition), through
    JSON as the CLI's output is (so that tuples and numpy values would show)."""
    plain = {k: v for k, v in result.items() if k != "contacts_array"}
    return json.loads(json.dumps(plain))


def assert_same_result(python_result, cli_result):
    a, b = without_timings(python_json(python_result)), without_timings(python_json(cli_result))
    assert sorted(a) == sorted(b), (set(a) ^ set(b))
    for key in b:
        assert a[key] == b[key], (key, a[key], b[key])


def spread_ids(count, m, offset=0):
    """m element ids spread over 0..count-1 (deterministic, no repeats)."""
    return sorted({(offset + (i * count) // m) % count for i in range(m)})

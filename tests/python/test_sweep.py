"""sweep and read_runs against `holdfast sweep` and its run log."""

import json
import subprocess

import pytest

import holdfast
from conftest import ROOT, cli_path

# The timings of a row and of its starts; everything else is the same for the same sweep.
ROW_TIMINGS = {"seconds"}


def comparable(rows):
    def strip(row):
        row = {k: v for k, v in row.items() if k not in ROW_TIMINGS}
        if "starts" in row:
            row["starts"] = [{k: v for k, v in s.items() if k not in ROW_TIMINGS} for s in row["starts"]]
        return row

    return [strip(r) for r in rows]


CONFIG = {
    "name": "python-test",
    "points": [3, 4],
    "mu": [0.1, 0.5],
    "seeds": 2,
    "model": [{"path": "datasets/square.xy"}, {"path": "datasets/octahedron.off", "points": [4]}],
    "solver": [{"id": "swap"}, {"id": "swap", "label": "swap-random", "settings": {"sampling": "random"}},
               {"id": "exhaustive"}],
}

CONFIG_TOML = """name = "python-test"
root = "{root}"
points = [3, 4]
mu = [0.1, 0.5]
seeds = 2

[[model]]
path = "datasets/square.xy"

[[model]]
path = "datasets/octahedron.off"
points = [4]

[[solver]]
id = "swap"

[[solver]]
id = "swap"
label = "swap-random"
settings = {{ sampling = "random" }}

[[solver]]
id = "exhaustive"
"""


@pytest.fixture(scope="module")
def cli_rows(tmp_path_factory):
    program = cli_path()
    if program is None:
        pytest.skip("the holdfast program is not built")
    folder = tmp_path_factory.mktemp("cli-sweep")
    config = folder / "config.toml"
    config.write_text(CONFIG_TOML.format(root=ROOT))
    out = folder / "runs"
    done = subprocess.run([program, "sweep", str(config), "--output", str(out), "--jobs", "2", "--quiet"],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    with open(out / "runs.jsonl") as lines:
        return [json.loads(line) for line in lines if line.strip()]


def test_sweep_of_a_dict_is_the_cli_sweep(cli_rows, tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)  # a dict's paths are relative to the current folder
    events = []
    rows = holdfast.sweep(CONFIG, output=tmp_path / "runs", jobs=2, progress=events.append, as_dicts=True)
    assert comparable(rows) == comparable(cli_rows)
    assert events and events[-1]["done"] == events[-1]["total"] == len(rows)
    assert comparable(holdfast.read_runs(tmp_path / "runs", as_dicts=True)) == comparable(cli_rows)


def test_sweep_of_a_file_is_the_cli_sweep(cli_rows, tmp_path):
    config = tmp_path / "config.toml"
    config.write_text(CONFIG_TOML.format(root=ROOT))
    rows = holdfast.sweep(str(config), output=str(tmp_path / "runs"), jobs=1, as_dicts=True)
    assert comparable(rows) == comparable(cli_rows)
    # A second sweep into the same folder is refused unless resumed; resumed, nothing runs again.
    with pytest.raises(ValueError):
        holdfast.sweep(str(config), output=str(tmp_path / "runs"))
    again = holdfast.sweep(str(config), output=str(tmp_path / "runs"), resume=True, as_dicts=True)
    assert again == rows


def test_read_runs_gives_a_data_frame_with_pandas(cli_rows, tmp_path):
    rows = holdfast.sweep(dict(CONFIG, root=ROOT), output=tmp_path / "runs", as_dicts=True)
    table = holdfast.read_runs(tmp_path / "runs")
    try:
        import pandas  # noqa: F401
    except ImportError:
        assert table == rows
    else:
        assert list(table["run_id"]) == [r["run_id"] for r in rows]


def test_bad_configs_raise_value_error(tmp_path):
    with pytest.raises(ValueError, match="sweep config"):
        holdfast.sweep(dict(CONFIG, root=ROOT, mu="lots"), output=tmp_path / "a")
    with pytest.raises(ValueError, match="bogus"):
        holdfast.sweep(dict(CONFIG, root=ROOT, bogus=1), output=tmp_path / "b")
    with pytest.raises(OSError):
        holdfast.sweep(str(tmp_path / "missing.toml"), output=tmp_path / "c")
    with pytest.raises(OSError):
        holdfast.read_runs(tmp_path / "nothing-here")


def test_an_unreadable_task_file_raises_os_error(tmp_path):
    # As for evaluate: a file that cannot be read is an OSError, naming where the config names it.
    missing = str(tmp_path / "missing-task.txt")
    with pytest.raises(FileNotFoundError, match="sweep config:.*missing-task.txt"):
        holdfast.sweep(dict(CONFIG, root=ROOT, task=missing), output=tmp_path / "a")
    config = tmp_path / "sweep.toml"
    config.write_text(f'model = "{ROOT}/datasets/square.xy"\npoints = [4]\nmu = [0.5]\ntask = "{missing}"\n')
    with pytest.raises(FileNotFoundError, match="sweep.toml:4: task"):
        holdfast.sweep(str(config), output=tmp_path / "b")
    bad = tmp_path / "bad-task.txt"
    bad.write_text("1 2\n")
    with pytest.raises(ValueError, match="bad-task.txt:1"):
        holdfast.sweep(dict(CONFIG, root=ROOT, task=str(bad)), output=tmp_path / "c")


def test_skip_unreadable_runs_the_readable_models_with_a_warning(tmp_path):
    bad = tmp_path / "bad.xy"
    bad.write_text("0 0\n1 0\n1 x\n0 1\n")
    config = {"model": [{"path": f"{ROOT}/datasets/square.xy"}, {"path": str(bad)}], "points": [3], "mu": [0.5],
              "solver": [{"id": "exhaustive"}]}
    with pytest.raises(ValueError, match="bad.xy:3"):
        holdfast.sweep(config, output=tmp_path / "a")
    with pytest.warns(UserWarning, match="cannot be read: .*bad.xy:3"):
        rows = holdfast.sweep(config, output=tmp_path / "b", skip_unreadable=True, as_dicts=True)
    assert [row["status"] for row in rows] == ["proved-optimal"]


def test_a_missing_model_file_raises_file_not_found(tmp_path):
    config = {"model": [{"path": str(tmp_path / "missing.off")}], "points": [3], "mu": [0.5]}
    with pytest.raises(FileNotFoundError, match="missing.off"):
        holdfast.sweep(config, output=tmp_path / "a")


def test_cases_a_model_is_too_small_for_are_warned_of(tmp_path):
    config = {"model": [{"path": f"{ROOT}/datasets/square.xy"}, {"path": f"{ROOT}/datasets/lshape.xy"}],
              "points": [4, 5], "mu": [0.5], "solver": [{"id": "exhaustive"}]}
    with pytest.warns(UserWarning, match=r"too few elements: .*square.xy: m = 5 \(4 elements\)"):
        holdfast.sweep(config, output=tmp_path / "a", as_dicts=True)

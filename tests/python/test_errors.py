"""Bad input raises ValueError or OSError with the line the CLI prints, never a crash."""

import os
import re
import shlex

import numpy as np
import pytest

import holdfast
from conftest import BAD_INPUT, DATASETS


def dataset(name):
    return os.path.join(DATASETS, name)


def bad_model_cases():
    """The bad-input corpus's `info FILE` cases with their exact line (tests/bad-input/cases.txt)."""
    cases, args = [], None
    with open(os.path.join(BAD_INPUT, "cases.txt")) as corpus:
        for line in corpus:
            line = line.rstrip("\n")
            if line.startswith("$ "):
                args = shlex.split(line[2:])
            elif line.startswith("= ") and args and args[0] == "info" and len(args) == 2:
                path = args[1].replace("{files}", os.path.join(BAD_INPUT, "files"))
                expected = line[2:].replace("{files}", os.path.join(BAD_INPUT, "files"))
                cases.append((path, expected))
                args = None
    return cases


BAD_MODELS = bad_model_cases()


def test_the_corpus_has_model_cases():
    assert len(BAD_MODELS) >= 10


@pytest.mark.parametrize("path, line", BAD_MODELS, ids=[os.path.basename(p) for p, _ in BAD_MODELS])
def test_bad_model_files_raise_the_cli_line(path, line):
    assert line.startswith("holdfast: ")
    with pytest.raises((ValueError, OSError)) as raised:
        holdfast.load_model(path)
    assert str(raised.value) == line[len("holdfast: "):]
    # Data that is read but wrong is a ValueError; only a file that cannot be read is an OSError.
    if os.path.isfile(path) and os.access(path, os.R_OK):
        assert isinstance(raised.value, ValueError)


def test_missing_file_is_os_error(cli_error):
    path = dataset("no-such-model.off")
    with pytest.raises(FileNotFoundError) as raised:
        holdfast.load_model(path)
    assert str(raised.value) == cli_error("info", path)
    assert isinstance(raised.value, OSError)
    with pytest.raises(OSError):
        holdfast.search(path, 4)


def test_folder_is_os_error(cli_error):
    with pytest.raises(OSError) as raised:
        holdfast.load_model(DATASETS)
    assert str(raised.value) == cli_error("info", DATASETS)


def test_a_file_a_setting_names_is_os_error_whatever_the_model(tmp_path):
    # The error says which file it could not open; whether the model came from a file or from
    # arrays does not matter. A file that is read but holds bad data stays a ValueError.
    square = holdfast.Model(contour=[[0, 0], [1, 0], [1, 1], [0, 1]])
    missing = str(tmp_path / "missing-ids.txt")
    with pytest.raises(FileNotFoundError, match="missing-ids.txt: cannot open the candidates file"):
        holdfast.search(square, 3, mu=0.5, candidates=missing)
    with pytest.raises(IsADirectoryError, match="is a folder, not a candidates file"):
        holdfast.search(dataset("square.xy"), 3, mu=0.5, candidates=str(tmp_path))
    bad = tmp_path / "bad-ids.txt"
    bad.write_text("0\nzero\n")
    with pytest.raises(ValueError, match="bad-ids.txt:2"):
        holdfast.search(square, 3, mu=0.5, candidates=str(bad))
    with pytest.raises(FileNotFoundError, match="no-such-run"):
        holdfast.read_runs(tmp_path / "no-such-run")


# Settings the library refuses, each given to Python and to the CLI: the same line.
SETTING_CASES = [
    ("evaluate", "square.xy", dict(elements=[0, 1, 2], mu=-1)),
    ("evaluate", "square.xy", dict(elements=[0, 1, 2], cone_edges=5)),  # 3D only
    ("evaluate", "square.xy", dict(elements=[0, 1, 9])),
    ("evaluate", "square.xy", dict(elements=[0, 1, 1])),
    ("evaluate", "cube.off", dict(elements=[0, 1, 2], cone_norm="sideways")),
    ("evaluate", "cube.off", dict(elements=[0, 1, 2], torque_origin=[1, 2])),
    ("evaluate", "cube.off", dict(elements=[0, 1, 2], kernel="slow")),
    ("search", "square.xy", dict(points=9)),
    ("search", "square.xy", dict(points=0)),
    ("search", "cube.off", dict(points=4, solver="bogus")),
    ("search", "cube.off", dict(points=4, sampling="sometimes")),
    ("search", "cube.off", dict(points=4, max_visited=0)),
    ("search", "cube.off", dict(points=4, solver="exhaustive", target=0.1)),
    ("search", "cube.off", dict(points=4, candidates=[0, 1, 99])),
    ("search", "square.xy", dict(points=3, cone_edges=6)),  # 3D only
    ("search", "cube.off", dict(points=4, sampling="manual", starts="closest")),
]


def cli_args(command, model, settings):
    args = [command, dataset(model)]
    for key, value in settings.items():
        text = ",".join(map(str, value)) if isinstance(value, list) else str(value)
        args += ["--" + key.replace("_", "-"), text]
    return args


@pytest.mark.parametrize("command, model, settings", SETTING_CASES,
                         ids=[f"{c}-{'-'.join(s)}" for c, _, s in SETTING_CASES])
def test_bad_settings_raise_the_cli_line(command, model, settings, cli_error):
    line = cli_error(*cli_args(command, model, settings))
    function = getattr(holdfast, command)
    settings = dict(settings)
    with pytest.raises(ValueError) as raised:
        if command == "evaluate":
            function(dataset(model), settings.pop("elements"), **settings)
        else:
            function(dataset(model), **settings)
    assert str(raised.value) == line


def test_unknown_setting_is_refused_by_name():
    with pytest.raises(ValueError, match="bogus"):
        holdfast.search(dataset("cube.off"), 4, bogus=1)
    with pytest.raises(ValueError, match="max-visited"):
        holdfast.evaluate(dataset("cube.off"), [0, 1, 2], max_visited=3)


def test_negative_and_fractional_ids_are_refused():
    with pytest.raises(ValueError, match=re.escape("--elements: '-1' is not an element id")):
        holdfast.evaluate(dataset("square.xy"), [0, -1, 2])
    with pytest.raises(ValueError, match="is not an element id"):
        holdfast.evaluate(dataset("square.xy"), [0, 1.5, 2])
    with pytest.raises(ValueError, match="expected integers"):
        holdfast.evaluate(dataset("square.xy"), np.array([0.0, 1.0]))
    with pytest.raises(TypeError):
        holdfast.evaluate(dataset("square.xy"), "0,1,2")


def test_bad_values_are_type_errors():
    with pytest.raises(TypeError, match="mu"):
        holdfast.evaluate(dataset("square.xy"), [0, 1, 2], mu={"a": 1})
    with pytest.raises(TypeError, match="model"):
        holdfast.evaluate(42, [0, 1, 2])


def test_contacts_off_the_surface_are_refused(tmp_path, cli_error):
    model = holdfast.load_model(dataset("cube.off"))
    points = model.centres[:3] * 3.0  # far outside
    normals = model.normals[:3]
    csv = tmp_path / "c.csv"
    csv.write_text("".join(",".join(repr(float(v)) for v in [*p, *n]) + "\n" for p, n in zip(points, normals)))
    cli_line = cli_error("evaluate", dataset("cube.off"), "--contacts", csv)
    with pytest.raises(ValueError) as raised:
        holdfast.evaluate_contacts(model, points, normals)
    # The same problem, the contact named by its row from 0 (row 0 is the file's line 1)
    assert str(raised.value) == cli_line.replace(str(csv) + ":1: ", "contacts[0]: ")
    assert str(raised.value).startswith("contacts[0]: the contact is ")
    with pytest.raises(ValueError, match=r"^contacts\[0\]: the contact normal is zero$"):
        holdfast.evaluate_contacts(model, model.centres[:3], np.zeros((3, 3)))
    with pytest.raises(ValueError, match="points and normals"):
        holdfast.evaluate_contacts(model, model.centres[:3], model.normals[:2])


def test_neighborhood_on_a_contour_is_taken_with_a_note():
    """Both neighbourhoods coincide on a contour: taken, and the result says it changed nothing."""
    plain = holdfast.search(dataset("square.xy"), points=3)
    given = holdfast.search(dataset("square.xy"), points=3, neighborhood="standard")
    assert given["elements"] == plain["elements"] and given["q1"] == plain["q1"]
    assert len(given["notes"]) == 1 and "changes nothing on a contour" in given["notes"][0]
    assert "notes" not in plain

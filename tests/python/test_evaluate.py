"""evaluate, evaluate_contacts, check and evaluate_many against the CLI's JSON."""

import os

import numpy as np
import pytest

import holdfast
from conftest import DATASETS, MODELS, assert_same_result, model_id, spread_ids


def points_for(model):
    return 4 if model.dimension == 2 else 7


def ids_text(ids):
    return ",".join(map(str, ids))


@pytest.mark.parametrize("path", MODELS, ids=model_id)
def test_evaluate_is_the_cli_evaluate(path, cli):
    model = holdfast.load_model(path)
    ids = spread_ids(model.element_count, points_for(model), offset=1)
    # Defaults, then settings of every kind: a number, a choice, a list of numbers.
    assert_same_result(holdfast.evaluate(model, ids), cli("evaluate", path, "--elements", ids_text(ids)))
    origin = [0.1] * model.dimension
    python = holdfast.evaluate(path, ids, mu=0.25, cone_norm="unit-edge", torque_origin=origin, kernel=None)
    assert_same_result(python, cli("evaluate", path, "--elements", ids_text(ids), "--mu", 0.25,
                                   "--cone-norm", "unit-edge", "--torque-origin", ids_text(origin)))


def test_evaluate_settings_spelled_as_flags(cli):
    path = [m for m in MODELS if m.endswith("dodecahedron-60.off")][0]
    ids = [0, 9, 18, 27, 36, 45, 54]
    expected = cli("evaluate", path, "--elements", ids_text(ids), "--cone-edges", 5, "--lambda", 2.5, "--kernel", "hull")
    assert_same_result(holdfast.evaluate(path, ids, cone_edges=5, **{"lambda": 2.5}, kernel="hull"), expected)
    # lambda is a Python keyword: lambda_ (PEP 8's trailing underscore) names the setting too
    assert_same_result(holdfast.evaluate(path, ids, cone_edges=5, lambda_=2.5, kernel="hull"), expected)
    # numpy values are values too
    assert_same_result(holdfast.evaluate(path, np.array(ids), cone_edges=np.int64(5), **{"lambda": np.float64(2.5)},
                                         kernel="hull"), expected)


@pytest.mark.parametrize("path", MODELS, ids=model_id)
def test_contacts_array(path):
    model = holdfast.load_model(path)
    ids = spread_ids(model.element_count, points_for(model))
    result = holdfast.evaluate(model, ids)
    array = result["contacts_array"]
    d = model.dimension
    assert array.shape == (len(ids), 2 * d)
    np.testing.assert_array_equal(array[:, :d], model.centres[ids])
    np.testing.assert_array_equal(array[:, d:], model.normals[ids])
    assert [c["point"] for c in result["contacts"]] == array[:, :d].tolist()
    # A result's contacts_array evaluates again as it is, without normals given: the same quality
    # to rounding (the contacts reader normalises the unit normals again, as --contacts does).
    again = holdfast.evaluate_contacts(model, array)
    assert again["force_closure"] == result["force_closure"]
    for key in ("q1", "signed_q1"):
        assert again[key] == pytest.approx(result[key], rel=1e-12, abs=1e-15), key
    assert_same_result(again, holdfast.evaluate_contacts(model, array[:, :d], array[:, d:]))
    with pytest.raises(ValueError, match=f"n x {2 * d} array"):
        holdfast.evaluate_contacts(model, array[:, :d])


@pytest.mark.parametrize("path", MODELS, ids=model_id)
def test_evaluate_contacts_is_the_cli_evaluate_contacts(path, cli, tmp_path):
    model = holdfast.load_model(path)
    ids = spread_ids(model.element_count, points_for(model), offset=2)
    d = model.dimension
    # Contacts off the element centres: a third of the way to each element's first vertex,
    # still on the surface.
    if d == 3:
        first = model.vertices[model.faces[ids, 0]]
    else:
        first = model.contour[ids]
    points = model.centres[ids] + (first - model.centres[ids]) / 3
    normals = model.normals[ids] * 2.0  # not unit: normalised on the way in, as the file reader does
    csv = tmp_path / "contacts.csv"
    csv.write_text("".join(",".join(repr(float(v)) for v in [*p, *n]) + "\n" for p, n in zip(points, normals)))
    expected = cli("evaluate", path, "--contacts", csv, "--mu", 0.2)
    python = holdfast.evaluate_contacts(model, points, normals, mu=0.2)
    expected_without_file = dict(expected, contacts_file=None)
    assert_same_result(python, expected_without_file)


@pytest.mark.parametrize("path", [m for m in MODELS if m.endswith(("square.xy", "cube.off"))], ids=model_id)
def test_check_is_the_cli_check(path, cli):
    model = holdfast.load_model(path)
    ids = spread_ids(model.element_count, 4)  # Ipopt's LPs: seconds for 7 contacts in 3D
    assert_same_result(holdfast.check(model, ids, mu=0.3), cli("check", path, "--elements", ids_text(ids), "--mu", 0.3))
    # A wrong Q1 to check: the CLI exits 1 and prints the disagreement; Python returns it.
    wrong = holdfast.check(model, ids, mu=0.3, q1=0.05)
    assert_same_result(wrong, cli("check", path, "--elements", ids_text(ids), "--mu", 0.3, "--q1", 0.05, status=1))


def random_sets(model, count, m, seed=3):
    rng = np.random.default_rng(seed)
    m = min(m, model.element_count)
    return np.array([rng.choice(model.element_count, m, replace=False) for _ in range(count)])


@pytest.mark.parametrize("path", MODELS, ids=model_id)
def test_evaluate_many_is_evaluate_per_set(path):
    model = holdfast.load_model(path)
    sets = random_sets(model, 4, points_for(model))  # evaluate computes Q2: 0.1 s a set in 3D
    columns = holdfast.evaluate_many(model, sets, q2=True, mu=0.2)
    assert set(columns) == {"q1", "signed_q1", "force_closure", "q2", "q3"}
    for i, ids in enumerate(sets):
        one = holdfast.evaluate(model, ids, mu=0.2)
        assert columns["force_closure"][i] == one["force_closure"], i
        # The batch takes its wrenches from the table of every element, evaluate builds one for
        # the set: the same numbers but for the last bits (the kernel's tolerance is 1e-9
        # relative). The batch equals the CLI's --sets exactly (the next test).
        for key in ("q1", "signed_q1", "q2", "q3"):
            assert columns[key][i] == pytest.approx(one[key], rel=1e-9, abs=1e-15), (key, i)
    assert set(holdfast.evaluate_many(model, sets, mu=0.2)) == {"q1", "signed_q1", "force_closure"}


def test_evaluate_many_is_the_cli_sets(cli_lines, tmp_path):
    path = [m for m in MODELS if m.endswith("pawn-312.off")][0]
    model = holdfast.load_model(path)
    sets = random_sets(model, 20, 7)
    sets_file = tmp_path / "sets.txt"
    sets_file.write_text("".join(ids_text(s) + "\n" for s in sets))
    rows = cli_lines("evaluate", path, "--sets", sets_file, "--mu", 0.1)
    columns = holdfast.evaluate_many(path, sets.tolist(), q2=True, mu=0.1)
    assert len(rows) == len(sets)
    for i, row in enumerate(rows):
        for key in ("q1", "signed_q1", "force_closure", "q2", "q3"):
            assert columns[key][i] == row[key], (key, i)


def test_evaluate_many_does_not_depend_on_threads():
    model = holdfast.load_model([m for m in MODELS if m.endswith("pawn-1248.off")][0])
    sets = random_sets(model, 400, 7, seed=11)
    one = holdfast.evaluate_many(model, sets, threads=1)
    two = holdfast.evaluate_many(model, sets, threads=2)
    every = holdfast.evaluate_many(model, sets)
    for key in one:
        np.testing.assert_array_equal(one[key], two[key])
        np.testing.assert_array_equal(one[key], every[key])
    assert one["force_closure"].dtype == np.bool_


def test_evaluate_many_accepts_ragged_lists_and_int64():
    model = holdfast.load_model([m for m in MODELS if m.endswith("square.xy")][0])
    columns = holdfast.evaluate_many(model, [[0, 1, 2, 3], [0, 2], [1, 2, 3]], mu=0.5)
    assert columns["q1"][0] == holdfast.evaluate(model, [0, 1, 2, 3], mu=0.5)["q1"]
    assert columns["q1"][1] == holdfast.evaluate(model, [0, 2], mu=0.5)["q1"]
    as64 = holdfast.evaluate_many(model, np.array([[0, 1, 2, 3]], dtype=np.int64), mu=0.5)
    assert as64["q1"][0] == columns["q1"][0]
    # Views with negative strides, over a buffer large enough that reading past it would crash,
    # are read in their own order.
    rng = np.random.default_rng(7)
    sets = np.array([rng.choice(4, 3, replace=False) for _ in range(20000)], dtype=np.int64)
    forward = holdfast.evaluate_many(model, sets, mu=0.5, threads=1)
    for view, order in ((sets[::-1], slice(None, None, -1)), (sets[:, ::-1], slice(None))):
        assert list(holdfast.evaluate_many(model, view, mu=0.5, threads=1)["q1"]) == list(forward["q1"][order])


@pytest.mark.parametrize(
    "sets, message",
    [
        ([[0, 1, 99]], r"^sets\[0\]: element 99 is out of range: the model has 4 elements \(ids 0 to 3\)$"),
        (np.array([[0, 1, 99]]), r"^sets\[0\]: element 99 is out of range"),
        ([[0, 1, 2], [1, 1, 2]], r"^sets\[1\]: element 1 is repeated$"),
        ([[0, -1, 2]], r"^sets\[0\]: '-1' is not an element id \(a whole number >= 0\)$"),
        (np.array([[0, -1, 2]]), r"^sets\[0\]: '-1' is not an element id"),
        ([[0, 1], []], r"^sets\[1\]: no element ids given$"),
        (np.array([[0.0, 1.0, 2.0]]), r"sets: expected integers"),
        (np.array([0, 1, 2]), r"sets: expected an N x m array"),
    ],
)
def test_evaluate_many_refuses_bad_sets(sets, message):
    model = holdfast.load_model([m for m in MODELS if m.endswith("square.xy")][0])
    with pytest.raises(ValueError, match=message):
        holdfast.evaluate_many(model, sets)


def test_evaluate_many_threads_are_checked_by_the_library():
    model = holdfast.load_model([m for m in MODELS if m.endswith("square.xy")][0])
    with pytest.raises(ValueError, match="threads"):
        holdfast.evaluate_many(model, [[0, 1, 2]], threads=-1)


def test_force_norm_linf_is_the_cli_and_the_minkowski_sum(cli):
    # The force norm comes from the case declaration like every contact setting (issue 21).
    path = os.path.join(DATASETS, "square.xy")
    ids = [0, 1, 2, 3]
    linf = holdfast.evaluate(path, ids, mu=0.5, lambda_=1, force_norm="linf")
    assert_same_result(linf, cli("evaluate", path, "--elements", "0,1,2,3", "--mu", 0.5, "--lambda", 1,
                                 "--force-norm", "linf"))
    l1 = holdfast.evaluate(path, ids, mu=0.5, lambda_=1)
    assert abs(l1["q1"] - 0.25) < 1e-12
    assert abs(linf["q1"] - 0.95346) < 1e-5
    assert linf["force_norm"] == "linf" and l1["force_norm"] == "l1"
    with pytest.raises(ValueError, match="force-norm"):
        holdfast.evaluate(path, ids, force_norm="l2")


def test_quality_q1_leaves_the_volume_out(cli):
    """quality="q1" (issue 20): Q2 and Q3 are None, never 0; Q1 and the rest as with quality="all"."""
    path = [m for m in MODELS if m.endswith("dodecahedron-60.off")][0]
    ids = [0, 9, 18, 27, 36, 45, 54]
    full = holdfast.evaluate(path, ids, mu=0.3)
    alone = holdfast.evaluate(path, ids, mu=0.3, quality="q1")
    assert full["q2"] > 0
    assert alone["q2"] is None and alone["q3"] is None
    assert alone["q1"] == full["q1"] and alone["signed_q1"] == full["signed_q1"]
    assert_same_result(alone, cli("evaluate", path, "--elements", ids_text(ids), "--mu", 0.3, "--quality", "q1"))
    searched = holdfast.search(path, points=4, mu=0.3, quality="q1", max_visited=30)
    assert searched["q2"] is None
    with pytest.raises(ValueError, match="--quality q1"):
        holdfast.search(path, points=4, measure="q2", quality="q1")


def test_task_wrenches_as_data_are_the_cli_task_file(cli, tmp_path):
    """task= takes the wrenches themselves (a list of rows or a 2-D array) as well as a file: the
    same factor as the CLI's --task FILE, and the result names the task it is of."""
    path = os.path.join(DATASETS, "square.xy")
    ids = [0, 1, 2, 3]
    rows = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.25]]
    task_file = tmp_path / "task.txt"
    task_file.write_text("".join(" ".join(map(str, row)) + "\n" for row in rows))
    from_file = cli("evaluate", path, "--elements", "0,1,2,3", "--mu", 0.5, "--task", task_file)
    assert from_file["task"] == str(task_file)
    for given in (rows, np.array(rows), [tuple(row) for row in rows]):
        result = holdfast.evaluate(path, ids, mu=0.5, task=given)
        assert result["task_factor"] == from_file["task_factor"]
        assert result["task_wrench"] == from_file["task_wrench"]
        assert_same_result(result, cli("evaluate", path, "--elements", "0,1,2,3", "--mu", 0.5, "--task", result["task"]))
    assert holdfast.evaluate(path, ids, mu=0.5, task=[1, 0, -0.5])["task_factor"] > 0  # one wrench, one row
    assert holdfast.evaluate(path, ids, mu=0.5)["task"] == "none"
    with pytest.raises(ValueError, match="wrench 2.*found 2 fields"):
        holdfast.evaluate(path, ids, task=[[1, 0, 0], [1, 0]])
    with pytest.raises(ValueError, match="zero wrench"):
        holdfast.evaluate(path, ids, task=[[0, 0, 0]])
    for empty in ([], [[]], ""):
        with pytest.raises(ValueError, match="no task wrench given"):
            holdfast.evaluate(path, ids, task=empty)
    with pytest.raises(TypeError, match="deeper"):
        holdfast.evaluate(path, ids, task=[[[1, 0, 0]]])
    with pytest.raises(TypeError, match="3-D array"):
        holdfast.evaluate(path, ids, task=np.zeros((2, 2, 3)))
    # A task file that cannot be read is an OSError, as a model file is; one read but wrong a ValueError.
    with pytest.raises(FileNotFoundError):
        holdfast.evaluate(path, ids, task=str(tmp_path / "missing.txt"))
    with pytest.raises(IsADirectoryError):
        holdfast.evaluate(path, ids, task=str(tmp_path))
    bad = tmp_path / "bad.txt"
    bad.write_text("1 2\n")
    with pytest.raises(ValueError, match="bad.txt:1"):
        holdfast.evaluate(path, ids, task=str(bad))

"""Models: files, arrays (numpy, trimesh-style), the read-only geometry, info()."""

import os

import numpy as np
import pytest

import holdfast
from conftest import MODELS, assert_same_result, model_id, spread_ids


@pytest.mark.parametrize("path", MODELS, ids=model_id)
def test_info_is_the_cli_info(path, cli):
    model = holdfast.load_model(path)
    assert model.info() == cli("info", path)
    assert holdfast.info(path) == model.info()


def test_refined_info_is_the_cli_info(cli):
    path = os.path.join(os.path.dirname(MODELS[0]), "square.xy")
    assert holdfast.load_model(path, refine=2).info() == cli("info", path, "--refine", 2)
    assert holdfast.info(path, refine=2) == cli("info", path, "--refine", 2)


@pytest.mark.parametrize("path", MODELS, ids=model_id)
def test_geometry_agrees_with_info(path):
    model = holdfast.load_model(path)
    info = model.info()
    d = model.dimension
    assert d == info["dimension"]
    assert model.element_count == info["element_count"]
    assert model.vertices.shape == (info["vertices"], d)
    assert model.centres.shape == (model.element_count, d)
    assert model.normals.shape == (model.element_count, d)
    np.testing.assert_allclose(np.linalg.norm(model.normals, axis=1), 1.0, rtol=1e-12)
    np.testing.assert_allclose(model.centroid, info["centroid"], rtol=0, atol=1e-12 * model.rho)
    assert model.rho == pytest.approx(info["rho"], rel=1e-12)
    if d == 3:
        assert model.faces.shape == (model.element_count, 3) and model.faces.dtype == np.int64
        assert model.contour is None
        # centres are the triangles' centroids
        np.testing.assert_allclose(model.centres, model.vertices[model.faces].mean(axis=1), atol=1e-12 * model.rho)
    else:
        assert model.faces is None
        np.testing.assert_array_equal(model.contour, model.vertices)
        nxt = np.roll(model.contour, -1, axis=0)
        np.testing.assert_allclose(model.centres, (model.contour + nxt) / 2, atol=1e-12 * model.rho)


def test_geometry_is_read_only():
    model = holdfast.load_model(MODELS[0])
    for name in ("centres", "normals", "centroid", "vertices"):
        array = getattr(model, name)
        assert not array.flags.writeable, name
        with pytest.raises(ValueError):
            array[0] = 0


def from_arrays(model, **kw):
    if model.dimension == 3:
        return holdfast.Model(vertices=model.vertices, faces=model.faces, **kw)
    return holdfast.Model(contour=model.contour, **kw)


@pytest.mark.parametrize("path", MODELS, ids=model_id)
def test_model_from_its_arrays_is_the_model(path):
    loaded = holdfast.load_model(path)
    rebuilt = from_arrays(loaded, name=path)
    # Same name, same arrays: every derived number and every result is the same.
    assert rebuilt.info() == loaded.info()
    for name in ("centres", "normals", "centroid", "vertices"):
        np.testing.assert_array_equal(getattr(rebuilt, name), getattr(loaded, name))
    ids = spread_ids(loaded.element_count, 4 if loaded.dimension == 2 else 7)
    assert_same_result(holdfast.evaluate(rebuilt, ids, mu=0.3), holdfast.evaluate(loaded, ids, mu=0.3))


def test_array_models_are_named():
    loaded = holdfast.load_model(MODELS[0])
    assert from_arrays(loaded).name == "<arrays>"
    assert holdfast.evaluate(from_arrays(loaded, name="mine"), [0, 1, 2])["model"] == "mine"


class TrackedArray(np.ndarray):
    """What trimesh's mesh.vertices and mesh.faces are: an ndarray subclass."""


def test_trimesh_style_arrays_are_accepted():
    loaded = holdfast.load_model([m for m in MODELS if m.endswith("pawn-312.off")][0])
    reference = holdfast.evaluate(loaded, [0, 50, 100, 150, 200, 250, 300], mu=0.2)
    vertices = np.array(loaded.vertices).view(TrackedArray)
    faces64 = np.array(loaded.faces, dtype=np.int64).view(TrackedArray)
    variants = [
        (vertices, faces64),
        (np.asfortranarray(loaded.vertices), np.asfortranarray(loaded.faces.astype(np.int32))),
        (loaded.vertices.astype(np.float32).astype(np.float64), loaded.faces.astype(np.uint32)),
        (loaded.vertices.tolist(), loaded.faces.tolist()),
        (loaded.vertices[::-1][::-1], loaded.faces[:, [0, 1, 2]]),  # non-contiguous views
        (vertices, faces64[:, ::-1]),  # negative strides (the triangles turned: inward, which the model notices)
        (vertices, np.asfortranarray(faces64)[:, ::-1]),
    ]
    for v, f in variants:
        model = holdfast.Model(vertices=v, faces=f, name=loaded.name)
        result = holdfast.evaluate(model, [0, 50, 100, 150, 200, 250, 300], mu=0.2)
        assert result["q1"] == reference["q1"]
        assert result["elements"] == reference["elements"]


def test_a_setting_given_to_model_is_named():
    loaded = holdfast.load_model([m for m in MODELS if m.endswith("cube.off")][0])
    with pytest.raises(TypeError, match=r"^Model\(\) takes vertices=, faces=, contour= and name=, not allow_open=") as raised:
        holdfast.Model(vertices=loaded.vertices, faces=loaded.faces, allow_open=True)
    assert "array" not in str(raised.value)


def test_complex_coordinates_are_refused():
    loaded = holdfast.load_model([m for m in MODELS if m.endswith("cube.off")][0])
    with pytest.raises(ValueError, match="vertices: expected real numbers, got an array of complex128"):
        holdfast.Model(vertices=loaded.vertices + 0j, faces=loaded.faces)
    square = holdfast.load_model([m for m in MODELS if m.endswith("square.xy")][0])
    with pytest.raises(ValueError, match="contour: expected real numbers"):
        holdfast.Model(contour=np.asarray(square.vertices, dtype=np.complex64))
    contacts = holdfast.evaluate(square, [0, 1, 2, 3], mu=0.5)["contacts_array"]
    with pytest.raises(ValueError, match="contacts: expected real numbers"):
        holdfast.evaluate_contacts(square, contacts + 0j)
    with pytest.raises(ValueError, match="vertices: expected real numbers"):
        holdfast.Model(vertices=(loaded.vertices + 0j).tolist(), faces=loaded.faces)


def test_float_faces_are_refused():
    loaded = holdfast.load_model([m for m in MODELS if m.endswith("cube.off")][0])
    with pytest.raises(ValueError, match="faces: expected integers"):
        holdfast.Model(vertices=loaded.vertices, faces=loaded.faces + 0.5)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(vertices=np.zeros((4, 2)), faces=np.zeros((4, 3), int)), r"vertices: expected an n x 3 array"),
        (dict(vertices=np.zeros((4, 3)), faces=np.zeros((4, 2), int)), r"faces: expected an m x 3 array"),
        (dict(contour=np.zeros((4, 3))), r"contour: expected an n x 2 array"),
        (dict(vertices=np.zeros((4, 3))), r"give vertices= and faces="),
        (dict(contour=[[0, 0], [1, 0], [1, 1]], vertices=np.zeros((3, 3))), r"not both"),
        (dict(contour="square"), r"contour: expected"),
    ],
)
def test_bad_arrays_raise_value_error(kwargs, message):
    with pytest.raises(ValueError, match=message):
        holdfast.Model(**kwargs)


def test_array_models_get_the_file_checks(cli_error, tmp_path):
    # The same bad polygon as a file and as an array: the same problem, with the name in front.
    bowtie = [[0, 0], [1, 1], [1, 0], [0, 1]]
    path = tmp_path / "bowtie.xy"
    path.write_text("".join(f"{x} {y}\n" for x, y in bowtie))
    line = cli_error("info", path)
    with pytest.raises(ValueError) as raised:
        holdfast.Model(contour=bowtie, name="bowtie")
    problem = line.split(": ", 1)[1]  # after "FILE:LINE": an array has no lines
    assert str(raised.value) == "bowtie: " + problem
    # A mesh whose vertex ids go beyond its vertices is refused, not read out of bounds.
    cube = holdfast.load_model([m for m in MODELS if m.endswith("cube.off")][0])
    faces = np.array(cube.faces)
    faces[3, 1] = 10_000
    with pytest.raises(ValueError):
        holdfast.Model(vertices=cube.vertices, faces=faces)
    faces[3, 1] = -1
    with pytest.raises(ValueError):
        holdfast.Model(vertices=cube.vertices, faces=faces)
    faces[3, 1] = 2**40
    with pytest.raises(ValueError, match="too large"):
        holdfast.Model(vertices=cube.vertices, faces=faces)


def test_refine_with_a_model_is_refused():
    model = holdfast.load_model(MODELS[0])
    with pytest.raises(ValueError, match="refine applies to a model path"):
        holdfast.evaluate(model, [0, 1, 2], refine=1)


def test_refined_model_from_a_path(cli):
    path = [m for m in MODELS if m.endswith("square.xy")][0]
    ids = [0, 3, 5, 6]
    assert_same_result(holdfast.evaluate(path, ids, refine=1, mu=0.5),
                       cli("evaluate", path, "--refine", 1, "--elements", "0,3,5,6", "--mu", 0.5))


def test_pathlike_models():
    import pathlib

    assert holdfast.load_model(pathlib.Path(MODELS[0])).info() == holdfast.load_model(MODELS[0]).info()
    assert repr(holdfast.load_model(MODELS[0])).startswith("holdfast.Model(")

"""evaluate and evaluate_contacts write their dict straight from the library's result writer
(api/evaluation_fields.h), without the JSON: here against the same call through the JSON
(holdfast._evaluate_through_json, _evaluate_contacts_through_json: the library's JSON converted
key by key), on every bundled model, in key order and type as well as value."""

import math

import numpy as np
import pytest

import holdfast
from conftest import MODELS, model_id, spread_ids
from test_surface_options import LIDLESS


def assert_identical(fast, reference, where="result"):
    """Equal, and of the same types, with dicts' keys in the same order."""
    assert type(fast) is type(reference), (where, type(fast), type(reference))
    if isinstance(reference, dict):
        assert list(fast) == list(reference), (where, list(fast), list(reference))
        for key in reference:
            assert_identical(fast[key], reference[key], f"{where}[{key!r}]")
    elif isinstance(reference, list):
        assert len(fast) == len(reference), where
        for i, (a, b) in enumerate(zip(fast, reference)):
            assert_identical(a, b, f"{where}[{i}]")
    elif isinstance(reference, np.ndarray):
        assert fast.dtype == reference.dtype and fast.shape == reference.shape, where
        np.testing.assert_array_equal(fast, reference)
    elif isinstance(reference, float) and math.isnan(reference):
        assert math.isnan(fast), where
    else:
        assert fast == reference, (where, fast, reference)


# Defaults, then settings that change what is written: frictionless (edges_per_contact 1, a
# hint when too few), an explicit lambda, the hull kernel, the L-infinity force norm. Q2 and Q3
# (the 6D volume: a third of a second for 7 pawn contacts) are computed on the small sets only,
# and left out (None) on the large ones.
SETTINGS = [
    {},
    dict(mu=0.0),
    dict(mu=0.2, lambda_=0.5, cone_norm="unit-edge", kernel="hull"),
    dict(mu=0.4, force_norm="linf"),
]


def cases(model, offset):
    large = 4 if model.dimension == 2 else 7
    for settings in SETTINGS:
        yield spread_ids(model.element_count, 2, offset), settings
        yield spread_ids(model.element_count, large, offset), dict(settings, quality="q1")


@pytest.mark.parametrize("path", MODELS, ids=model_id)
def test_evaluate_is_its_json(path):
    model = holdfast.load_model(path)
    for ids, settings in cases(model, offset=1):
        assert_identical(holdfast.evaluate(model, ids, **settings),
                         holdfast._evaluate_through_json(model, ids, **settings))
    origin = [0.1] * model.dimension
    ids = spread_ids(model.element_count, 3)
    assert_identical(holdfast.evaluate(path, ids, torque_origin=origin),
                     holdfast._evaluate_through_json(path, ids, torque_origin=origin))


@pytest.mark.parametrize("path", MODELS, ids=model_id)
def test_evaluate_contacts_is_its_json(path):
    model = holdfast.load_model(path)
    for ids, settings in cases(model, offset=2):
        points, normals = model.centres[ids], model.normals[ids] * 3.0
        fast = holdfast.evaluate_contacts(model, points, normals, **settings)
        assert fast["elements"] is None and fast["contacts"][0]["element"] is None
        assert_identical(fast, holdfast._evaluate_contacts_through_json(model, points, normals, **settings))


def test_open_surface_is_its_json(tmp_path):
    path = tmp_path / "lidless.off"
    path.write_text(LIDLESS)
    for flip in (False, True):
        fast = holdfast.evaluate(str(path), [0, 4, 6, 8, 9], allow_open=True, flip_normals=flip, mu=0.3)
        assert "open_surface" in fast
        assert_identical(fast, holdfast._evaluate_through_json(str(path), [0, 4, 6, 8, 9], allow_open=True,
                                                               flip_normals=flip, mu=0.3))


def test_errors_are_the_same():
    model = holdfast.load_model([m for m in MODELS if m.endswith("square.xy")][0])
    for call in (holdfast.evaluate, holdfast._evaluate_through_json):
        with pytest.raises(ValueError, match="out of range"):
            call(model, [0, 99])
        with pytest.raises(ValueError, match="does not apply to evaluate"):
            call(model, [0, 1], points=3)

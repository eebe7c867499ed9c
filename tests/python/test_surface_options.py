"""Open surfaces and regions (issue 22, items 5 and 6) as keywords: allow_open=, flip_normals=,
region=[...] and exclude_region=[...] come from the case's declaration and give what the
command line gives."""

import os

import pytest

import holdfast
from conftest import DATASETS

# The box [0,1]^3 without its lid (z = 1), wound outward.
LIDLESS = """OFF
8 10 0
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
3 0 2 1
3 0 3 2
3 0 1 5
3 0 5 4
3 1 2 6
3 1 6 5
3 2 3 7
3 2 7 6
3 3 0 4
3 3 4 7
"""


@pytest.fixture
def lidless(tmp_path):
    path = tmp_path / "lidless.off"
    path.write_text(LIDLESS)
    return str(path)


def test_open_surface_needs_allow_open(lidless, cli):
    with pytest.raises(ValueError) as raised:
        holdfast.evaluate(lidless, [0, 4, 6, 8])
    assert "--allow-open" in str(raised.value)
    python = holdfast.evaluate(lidless, [0, 4, 6, 8, 9], allow_open=True, mu=0.3)
    command_line = cli("evaluate", lidless, "--elements", "0,4,6,8,9", "--allow-open", "--mu", 0.3)
    assert python["q1"] == command_line["q1"]
    assert python["torque_origin"] == [0.5, 0.5, 0.4]  # the area centroid
    flipped = holdfast.evaluate(lidless, [0, 4, 6, 8, 9], allow_open=True, flip_normals=True, mu=0.3)
    assert flipped["open_surface"]["normals"] == "flipped"
    assert flipped["contacts"][0]["normal"] == [-n + 0.0 for n in python["contacts"][0]["normal"]]


def test_regions_are_a_list_keyword(cli):
    pawn = os.path.join(DATASETS, "pawn-312.off")
    regions = ["normal:0,0,-1:40", "box:-10,-10,0.5,10,10,10"]
    python = holdfast.search(pawn, 4, max_visited=5, region=regions, exclude_region=["box:-10,-10,2,10,10,10"])
    command_line = cli("search", pawn, "--points", 4, "--max-visited", 5, "--region", regions[0], "--region",
                       regions[1], "--exclude-region", "box:-10,-10,2,10,10,10")
    assert python["candidates"] == command_line["candidates"]
    assert python["elements"] == command_line["elements"]
    with pytest.raises(ValueError) as raised:
        holdfast.search(pawn, 4, region=["normal:0,0,-1"])
    assert "--region" in str(raised.value)


def test_solvers_list_the_settings():
    names = [setting["name"] for setting in holdfast.solvers()["case_settings"]]
    for name in ("allow-open", "flip-normals", "region", "exclude-region"):
        assert name in names


def test_flip_normals_false_needs_no_allow_open():
    """At its default a setting counts as not given (issue 17): flip_normals=False on a closed
    model, without allow_open, is taken and changes nothing; True is refused."""
    square = os.path.join(DATASETS, "square.xy")
    plain = holdfast.evaluate(square, [0, 1, 2, 3])
    assert holdfast.evaluate(square, [0, 1, 2, 3], flip_normals=False)["q1"] == plain["q1"]
    with pytest.raises(ValueError, match="--flip-normals does not apply to --allow-open false"):
        holdfast.evaluate(square, [0, 1, 2, 3], flip_normals=True)

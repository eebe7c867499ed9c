"""search and solvers against the CLI's JSON, for every solver; progress; threads."""

import os
import subprocess

import pytest

import holdfast
from conftest import DATASETS, MODELS, ROOT, assert_same_result, cli_path, model_id


def dataset(name):
    return os.path.join(DATASETS, name)


def points_for(path):
    # 4 points on a contour, 7 on a mesh, as the README's examples; no more than the elements
    return min(4 if path.endswith(".xy") else 7, holdfast.load_model(path).element_count)


@pytest.mark.parametrize("path", MODELS, ids=model_id)
def test_swap_is_the_cli_swap(path, cli):
    m = points_for(path)
    python = holdfast.search(path, m, mu=0.1, max_visited=40)
    assert_same_result(python, cli("search", path, "--points", m, "--mu", 0.1, "--max-visited", 40))
    assert python["elements"] == sorted(python["elements"]) and len(python["elements"]) == m


@pytest.mark.parametrize(
    "args",
    [
        # exhaustive on small candidate sets: the proved optimum
        dict(model="octahedron.off", points=4, solver="exhaustive"),
        dict(model="pawn-312.off", points=4, solver="exhaustive", candidates=list(range(0, 301, 30))),
        dict(model="lshape.xy", points=3, solver="exhaustive", refine=1),
        # anneal with a budget, seeded
        dict(model="pawn-312.off", points=6, solver="anneal", seed=3, max_evaluations=1500),
        dict(model="square.xy", points=4, solver="anneal", seed=2, mu=0.0, max_evaluations=500),
        # polish from a set, and from swap's result
        dict(model="square.xy", points=4, mu=0.0, solver="polish", init=[0, 1, 2, 3]),
        dict(model="cube.off", points=4, solver="polish", init="swap", max_evaluations=300),
        # swap's own settings: random sampling and one start
        dict(model="pawn-312.off", points=5, solver="swap", sampling="random", seed=4, starts="closest",
             max_visited=50),
        dict(model="ellipse-2x1-400.xy", points=4, solver="swap", distance="discrete", max_stall=30, threads=1),
    ],
    ids=lambda a: f"{a['solver']}-{a['model']}",
)
def test_every_solver_is_the_cli(args, cli):
    args = dict(args)
    path = dataset(args.pop("model"))
    flags = []
    for key, value in args.items():
        text = ",".join(map(str, value)) if isinstance(value, list) else str(value)
        flags += ["--" + key.replace("_", "-"), text]
    assert_same_result(holdfast.search(path, **args), cli("search", path, *flags))


def test_search_does_not_depend_on_threads():
    path = dataset("pawn-312.off")
    one = holdfast.search(path, 6, max_visited=60, threads=1)
    two = holdfast.search(path, 6, max_visited=60, threads=2)
    assert one["elements"] == two["elements"] and one["q1"] == two["q1"]
    assert one["threads"] == 1 and two["threads"] == 2


def test_search_contacts_array():
    result = holdfast.search(dataset("cube.off"), 4, max_visited=10)
    model = holdfast.load_model(dataset("cube.off"))
    assert result["contacts_array"].shape == (4, 6)
    assert result["contacts_array"][:, :3].tolist() == model.centres[result["elements"]].tolist()


def test_progress_reaches_the_callback():
    events = []
    result = holdfast.search(dataset("pawn-1248.off"), 7, mu=0.1, max_visited=300, progress=events.append)
    assert events, "no progress event"
    for event in events:
        assert isinstance(event, holdfast.Progress)
        assert event.solver == "swap"
        assert event.unit
        assert event.total == 0 or 0 <= event.done <= event.total * (1 + 1e-12)
        assert event.evaluations <= result["evaluations"]
        assert str(event)  # the CLI's progress line
    # A callback does not change the result.
    plain = holdfast.search(dataset("pawn-1248.off"), 7, mu=0.1, max_visited=300)
    assert plain["elements"] == result["elements"] and plain["q1"] == result["q1"]


def test_solvers_is_the_cli_solvers(cli):
    assert holdfast.solvers() == cli("solvers")


def test_help_comes_from_the_declarations():
    listing = holdfast.solvers()
    doc = holdfast.search.__doc__
    for solver in listing["solvers"]:
        assert f'solver="{solver["id"]}"' in doc
        for setting in solver["settings"]:
            assert setting["name"].replace("-", "_") in doc
            assert " ".join(setting["help"].split()[:4]) in " ".join(doc.split())
    for key, value in listing.items():
        if key != "solvers" and isinstance(value, list):
            for setting in value:
                assert "--" + setting["name"] in doc, setting["name"]
    # evaluate's help lists the contact settings only, lambda as the keyword Python allows
    assert "  mu  (--mu" in holdfast.evaluate.__doc__
    assert "  lambda_  (--lambda" in holdfast.evaluate.__doc__
    assert "(--max-visited" not in holdfast.evaluate.__doc__ and "(--max-visited" in doc


def test_the_main_job_is_the_cli_main_job():
    """The issue's done criterion, as its two commands."""
    program = cli_path()
    if program is None:
        pytest.skip("the holdfast program is not built")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(filter(None, [os.environ.get("PYTHONPATH")])))
    code = ("import holdfast; r = holdfast.search('datasets/pawn-1248.off', points=7, mu=0.1, max_visited=300); "
            "print(r['elements'], r['q1'])")
    python = subprocess.run([os.environ.get("PYTHON", "/usr/bin/python3"), "-c", code], cwd=ROOT, env=env,
                            capture_output=True, text=True, timeout=120)
    assert python.returncode == 0, python.stderr
    import json

    done = subprocess.run([program, "search", "datasets/pawn-1248.off", "--points", "7", "--mu", "0.1",
                           "--max-visited", "300", "--json"], cwd=ROOT, capture_output=True, text=True, timeout=120)
    cli = json.loads(done.stdout)
    assert python.stdout.strip() == f"{cli['elements']} {cli['q1']}"

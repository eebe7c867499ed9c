"""The type stub names what the module has, and the module's functions have their help."""

import ast
import os

import holdfast
from conftest import ROOT


def test_the_stub_lists_every_name():
    with open(os.path.join(ROOT, "src", "python", "holdfast.pyi")) as stub:
        tree = ast.parse(stub.read())
    stubbed = {node.name for node in tree.body if isinstance(node, (ast.FunctionDef, ast.ClassDef))}
    public = {name for name in dir(holdfast) if not name.startswith("__")}
    assert stubbed == public


def test_every_function_has_help():
    for name in ("load_model", "info", "evaluate", "evaluate_contacts", "check", "search", "evaluate_many",
                 "solvers", "sweep", "read_runs"):
        assert len(getattr(holdfast, name).__doc__) > 100, name
    assert "vertices" in holdfast.Model.__init__.__doc__

"""The type stubs name the extension's API exactly: every public name of natgrad._natgrad and of
each of its classes is in _natgrad.pyi, and the stubs name nothing the module lacks (an editor
completes what exists)."""
import ast
import enum
import pathlib

import natgrad
from natgrad import _natgrad

STUB = pathlib.Path(natgrad.__file__).with_name("_natgrad.pyi")
ALIASES = {"Array", "ArrayLike"}  # the stubs' own shorthands


def stub_api():
    tree = ast.parse(STUB.read_text())
    api = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            members = set()
            for item in node.body:
                if isinstance(item, ast.FunctionDef) and not item.name.startswith("_"):
                    members.add(item.name)
                elif isinstance(item, ast.AnnAssign):
                    members.add(item.target.id)
                elif isinstance(item, ast.Assign):
                    members.update(t.id for t in item.targets)
            api[node.name] = members
        elif isinstance(node, ast.FunctionDef):
            api[node.name] = None
        elif isinstance(node, ast.AnnAssign) and node.target.id not in ALIASES:
            api[node.target.id] = None
    return api


def module_api():
    api = {}
    for name in dir(_natgrad):
        if name.startswith("_") and name != "__version__":
            continue
        value = getattr(_natgrad, name)
        if isinstance(value, type):
            members = {n for n in vars(value) if not n.startswith("_")}
            if "__members__" in vars(value):  # a pybind11 enum: its values, not name/value
                members = set(value.__members__)
            api[name] = members
        else:
            api[name] = None
    return api


def test_the_stubs_name_the_module_exactly():
    stubs, module = stub_api(), module_api()
    assert sorted(stubs) == sorted(module)
    for name, members in module.items():
        assert stubs[name] == members, name


def test_the_package_exports_the_module():
    assert {n for n in dir(natgrad) if not n.startswith("_")} >= set(module_api()) - {"__version__"}
    assert natgrad.__version__ == _natgrad.__version__ and natgrad.__version__.count(".") == 2
    assert set(natgrad.__all__) >= set(module_api()) - {"__version__"}
    assert all(hasattr(natgrad, name) for name in natgrad.__all__)

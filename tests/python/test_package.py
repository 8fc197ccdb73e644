"""The package as a user meets it: every name exported, typed in the stubs, documented."""
import ast
import inspect
import pathlib

import etalon


def stub_names():
    stubs = pathlib.Path(etalon.__file__).with_name("__init__.pyi")
    tree = ast.parse(stubs.read_text())
    return {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}, tree


def test_every_export_is_in_the_stubs_and_documented():
    names, _ = stub_names()
    assert set(etalon.__all__) == names
    for name in etalon.__all__:
        obj = getattr(etalon, name)
        assert obj.__doc__ and obj.__doc__.strip(), f"etalon.{name} has no docstring"


def test_every_method_is_in_the_stubs():
    _, tree = stub_names()
    for node in tree.body:
        if not isinstance(node, ast.ClassDef):
            continue
        cls = getattr(etalon, node.name)
        stubbed = {m.name for m in node.body if isinstance(m, ast.FunctionDef)} | \
                  {m.target.id for m in node.body if isinstance(m, ast.AnnAssign)}
        if issubclass(cls, BaseException):
            assert {"state", "value"} <= stubbed
            continue
        real = {m for m, _ in inspect.getmembers(cls) if not m.startswith("_")}
        assert real <= stubbed, (node.name, sorted(real - stubbed))


def test_the_package_is_typed():
    assert pathlib.Path(etalon.__file__).with_name("py.typed").exists()
    assert etalon.version().startswith("0.")

"""The hand-written stubs (_core.pyi) describe exactly what osmag._core has."""

import ast
import pathlib

import osmag
import osmag._core as core

STUB = pathlib.Path(osmag.__file__).with_name("_core.pyi")
ALIASES = {"PathLike", "Reference", "Place"}


def stub_tree():
    return ast.parse(STUB.read_text())


def test_every_stub_name_exists_and_every_public_name_has_a_stub():
    tree = stub_tree()
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
        elif isinstance(node, ast.Assign):
            names.update(t.id for t in node.targets)
    names -= ALIASES
    public = {n for n in dir(core) if not n.startswith("_")} | {"__version__"}
    assert names == public


def test_every_class_member_has_a_stub():
    for node in stub_tree().body:
        if not isinstance(node, ast.ClassDef) or issubclass(getattr(core, node.name), BaseException):
            continue
        cls = getattr(core, node.name)
        stubbed = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
        stubbed |= {n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
        dunders = {"__len__", "__getitem__", "__bool__", "__array__"}
        members = {n for n in vars(cls) if not n.startswith("__") or n in dunders}
        assert members <= stubbed, (node.name, members - stubbed)
        assert stubbed - {"__eq__", "__hash__", "__init__"} <= members, (node.name, stubbed - members)


def test_package_exports_the_core():
    assert set(osmag.__all__) == {n for n in dir(core) if not n.startswith("_")} | {"__version__"}
    init_stub = ast.parse(STUB.with_name("__init__.pyi").read_text())
    exported = {alias.asname for node in init_stub.body if isinstance(node, ast.ImportFrom) for alias in node.names}
    assert exported == set(osmag.__all__)

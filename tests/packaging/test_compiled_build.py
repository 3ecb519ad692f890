"""The compiled build and its pure-Python twin: one module list, closed types kept sound.

setup.py compiles ``tbsim.COMPILED_MODULES`` with Cython from the ``.py`` files, typed by the
``.pxd`` files beside them (setup.py reads that list). These tests check that it does, check that the switch
``TBSIM_PURE_PYTHON`` really loads the sources, and guard the trap of typed fields: a class
attribute named like a typed field (``radius = 0.1`` in a subclass body) would hide the field from
Python while compiled code reads the field, so two builds would differ. No class may do that.
"""

from __future__ import annotations

import ast
import importlib
import os
import pkgutil
import re
import subprocess
import sys
from pathlib import Path

import pytest

import tbsim

ROOT = Path(__file__).resolve().parents[2]


def _setup_py_module_list() -> list[str]:
    """What setup.py's ``compiled_modules()`` returns, run alone (running setup.py would build)."""
    tree = ast.parse((ROOT / "setup.py").read_text(encoding="utf-8"))
    reader = [n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == "compiled_modules"]
    assert reader, "setup.py has no compiled_modules()"
    namespace = {"os": os, "__file__": str(ROOT / "setup.py")}
    exec(compile(ast.Module(body=reader, type_ignores=[]), "setup.py", "exec"), namespace)
    return namespace["compiled_modules"]()


@pytest.mark.skipif(not (ROOT / "setup.py").is_file(), reason="needs the checkout's setup.py")
def test_setup_py_compiles_exactly_the_listed_modules() -> None:
    assert _setup_py_module_list() == list(tbsim.COMPILED_MODULES)


def test_every_compiled_module_has_its_declarations_beside_it() -> None:
    for name in tbsim.COMPILED_MODULES:
        spec = importlib.util.find_spec(name)
        assert spec is not None and spec.origin is not None, name
        folder = Path(spec.origin).parent
        leaf = name.rpartition(".")[2]
        assert (folder / f"{leaf}.py").is_file(), name  # the single source, readable as Python
        if (ROOT / "setup.py").is_file():  # the declarations stay in the checkout (not installed)
            assert (ROOT / _source_path(name)).with_suffix(".pxd").is_file(), name


def _typed_fields() -> dict[str, set[str]]:
    """Class name -> the typed field names its .pxd declares (``cdef public <type> a, b``)."""
    fields: dict[str, set[str]] = {}
    for name in tbsim.COMPILED_MODULES:
        pxd = ROOT / _source_path(name).replace(".py", ".pxd")
        if not pxd.is_file():
            continue
        current = None
        for line in pxd.read_text(encoding="utf-8").splitlines():
            m = re.match(r"cdef class (\w+)", line)
            if m:
                current = m.group(1)
                fields[current] = set()
                continue
            m = re.match(r"\s+cdef (?:public |readonly )?[\w ]+? ((?:\w+, )*\w+)$", line)
            if current and m and "(" not in line:
                fields[current] |= {f.strip() for f in m.group(1).split(",") if not f.strip().startswith("__")}
    return fields


def _subclasses(cls: type) -> list[type]:
    out = []
    for sub in cls.__subclasses__():
        out += [sub, *_subclasses(sub)]
    return out


def test_no_class_hides_a_typed_field_behind_a_class_attribute() -> None:
    from tbsim.objects.base import SimulatedObject

    front = {"render", "envs", "batch", "experiments", "commands", "dsc", "plugins", "learning", "kernel"}
    world = [f"tbsim.{info.name}" for info in pkgutil.iter_modules(tbsim.__path__)
             if info.ispkg and info.name not in front]  # the domains and their world objects
    assert {"tbsim.objects", "tbsim.soccer", "tbsim.forage"} <= set(world)
    for package in world:  # import every world object class there is
        pkg = importlib.import_module(package)
        for info in pkgutil.walk_packages(pkg.__path__, package + "."):
            importlib.import_module(info.name)
    fields = _typed_fields()
    assert {"x", "y", "radius"} <= fields["SimulatedObject"] and "st" in fields["SocSmallSensors"]
    for cls in [SimulatedObject, *_subclasses(SimulatedObject)]:
        compiled = [k for k in cls.__mro__ if k.__module__ in tbsim.COMPILED_MODULES and k.__name__ in fields]
        typed = set().union(*(fields[k.__name__] for k in compiled))
        for klass in cls.__mro__:
            if klass in compiled:
                continue  # the extension types themselves (their descriptors are the fields)
            clash = sorted(typed & set(vars(klass)))
            assert not clash, f"{klass.__module__}.{klass.__name__} sets {clash} as class attributes"


def _fresh(code: str, **env: str) -> str:
    out = subprocess.run([sys.executable, "-P", "-c", code], env={**os.environ, **env}, capture_output=True,
                         text=True, timeout=120, check=False)
    assert out.returncode == 0, out.stderr
    return out.stdout.strip()


def test_pure_python_switch_loads_the_sources() -> None:
    code = ("import importlib, tbsim\n"
            "print(all(importlib.import_module(m).__file__.endswith('.py') for m in tbsim.COMPILED_MODULES))\n"
            "print(tbsim.compiled_modules(), tbsim.build())")
    assert _fresh(code, TBSIM_PURE_PYTHON="1").splitlines() == [
        "True", "[] pure-Python build: TBSIM_PURE_PYTHON is set"]


def test_the_build_named_is_the_build_loaded() -> None:
    compiled = tbsim.compiled_modules()
    if tbsim.build() == "compiled build":
        assert compiled == list(tbsim.COMPILED_MODULES)
        from tbsim.geometry.vec2 import Vec2

        assert type(vars(Vec2)["x"]).__name__ == "getset_descriptor"  # a typed C field
    else:
        assert len(compiled) < len(tbsim.COMPILED_MODULES) or "fdlibm" in tbsim.build()


@pytest.mark.parametrize("pure", [False, True])
def test_version_names_the_build(pure: bool) -> None:
    out = subprocess.run([sys.executable, "-P", "-m", "tbsim", "--version"], capture_output=True, text=True,
                         env={**os.environ, "TBSIM_PURE_PYTHON": "1" if pure else ""}, timeout=120, check=False)
    assert out.returncode == 0, out.stderr
    first = out.stdout.splitlines()[0]
    if pure:
        assert first == f"tbsim {tbsim.__version__} (pure-Python build: TBSIM_PURE_PYTHON is set)"
    else:
        assert "TBSIM_PURE_PYTHON is set" not in first
        if not tbsim.pure_python_requested():  # else this process cannot name the unforced build
            assert first == f"tbsim {tbsim.__version__} ({tbsim.build()})"


def test_no_extension_in_the_checkout_is_older_than_its_sources() -> None:
    """A stale extension would run old code while the sources say otherwise: rebuild (pip install -e .)."""
    if not (ROOT / "setup.cfg").is_file():
        pytest.skip("an installed package: the wheel's files carry no edit times")
    for name in tbsim.COMPILED_MODULES:
        source = ROOT / _source_path(name)
        for ext in source.parent.glob(source.stem + ".*.so"):
            for src in (source, source.with_suffix(".pxd")):
                if src.is_file():
                    assert ext.stat().st_mtime >= src.stat().st_mtime, (
                        f"{ext.name} is older than {src.name}: run `pip install -e .` again")


def _source_path(module: str) -> str:
    if module.startswith("tbsim.controllers."):
        return "controllers/" + module[len("tbsim.controllers."):].replace(".", "/") + ".py"
    return module.replace(".", "/") + ".py"

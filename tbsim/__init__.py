"""tbsim: TeamBots' TBSim simulator and SoccerBots, reborn in Python.

TeamBots is Copyright (c) 1999, 2000 Tucker Balch, Georgia Tech Research Corporation (GTRC)
and Carnegie Mellon University (CMU). tbsim is a derivative work that reproduces its behaviour,
constants and file format; see README.md and COPYRIGHT_TeamBots.txt.

The public Python API (see the README's "Python API"): :func:`load` a scene, :func:`run` it,
or step it with a :class:`Kernel`; results are dataclasses with ``to_json()``.
"""

from __future__ import annotations

import os
import sys
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

ACKNOWLEDGEMENT = (
    "tbsim reimplements TeamBots 2.0e. TeamBots is Copyright (c) 1999, 2000 "
    "Tucker Balch, GTRC and CMU. All rights reserved."
)

__all__ = ["ACKNOWLEDGEMENT", "Kernel", "RunContext", "RunResult", "TrialResult", "load",
           "make_kernel", "run", "__version__"]

#: name -> "module:attribute", imported on first use so that ``import tbsim`` stays cheap
_API = {
    "load": "tbsim.api:load",
    "run": "tbsim.api:run",
    "make_kernel": "tbsim.api:make_kernel",
    "Kernel": "tbsim.kernel.kernel:Kernel",
    "RunContext": "tbsim.kernel.context:RunContext",
    "RunResult": "tbsim.kernel.results:RunResult",
    "TrialResult": "tbsim.kernel.results:TrialResult",
}

if TYPE_CHECKING:
    from tbsim.api import load, make_kernel, run
    from tbsim.kernel.context import RunContext
    from tbsim.kernel.kernel import Kernel
    from tbsim.kernel.results import RunResult, TrialResult


# -- running from a source checkout without installing -----------------------------------------
# setup.cfg installs the top-level controllers/ and descriptions/ folders as tbsim.controllers and
# tbsim.descriptions. In a checkout that is not installed (python -m tbsim, python -m pytest from its
# root) they stand beside tbsim/; this finder gives them the same two names, and no other, so code
# sees one layout wherever it runs. An installed wheel has the folders inside tbsim/ and skips it;
# an editable install maps the same folders through setuptools' own finder, which runs first.

#: package name -> folder at the top of the checkout (the mapping setup.cfg installs)
_MAPPED = {"tbsim.controllers": "controllers", "tbsim.descriptions": "descriptions"}


class _CheckoutFinder:
    """Finds exactly the mapped packages (their sub-modules follow from ``__path__``)."""

    def __init__(self, folders: dict[str, str]) -> None:
        self.folders = folders

    def find_spec(self, fullname: str, path: Any = None, target: Any = None) -> Any:
        folder = self.folders.get(fullname)
        if folder is None:
            return None
        import importlib.util

        return importlib.util.spec_from_file_location(
            fullname, os.path.join(folder, "__init__.py"), submodule_search_locations=[folder])


def _map_checkout_folders(package_dir: str) -> None:
    """Install the finder if ``package_dir`` is a checkout's ``tbsim/`` lacking the mapped packages."""
    root = os.path.dirname(os.path.abspath(package_dir))
    if not os.path.isfile(os.path.join(root, "setup.cfg")):
        return
    folders = {}
    for name, folder in _MAPPED.items():
        inside = os.path.join(package_dir, name.rsplit(".", 1)[-1])
        beside = os.path.join(root, folder)
        if not os.path.isdir(inside) and os.path.isfile(os.path.join(beside, "__init__.py")):
            folders[name] = beside
    if folders and not any(isinstance(f, _CheckoutFinder) for f in sys.meta_path):
        sys.meta_path.append(_CheckoutFinder(folders))


_map_checkout_folders(__path__[0])


# -- which build runs ----------------------------------------------------------------------------
# ``pip install .`` compiles the per-step path into extension modules (setup.py): the C fdlibm, and
# the modules below, compiled by Cython from these same .py files with the types of the .pxd files
# beside them. Each extension has a pure-Python twin that gives the same bits, used when the
# extension is absent or when TBSIM_PURE_PYTHON asks for it (read once, when tbsim is imported:
# a finder then loads the .py source of each compiled module instead of its extension).

#: Set (to anything but empty or "0") to run every module interpreted, even where it was compiled.
PURE_PYTHON_ENV = "TBSIM_PURE_PYTHON"

#: The modules Cython compiles (setup.py reads this list), all in one build because they build
#: each other's objects (typed classes are closed types).
COMPILED_MODULES = (
    "tbsim.geometry.vec2",
    "tbsim.objects.base",
    "tbsim.soccer.sensors",
    "tbsim.soccer.robot",
    "tbsim.soccer.ball",
    "tbsim.controllers.clay.node",
    "tbsim.controllers.clay.combinators",
    "tbsim.controllers.clay.soccer",
    "tbsim.controllers.soccer.aik_obstacles",
    "tbsim.controllers.soccer.aikhomog",
    "tbsim.controllers.soccer.basicteam",
    # -- the learning path (issue 14): tile coding, traces, weight rows --
    "tbsim.learning.grid",
    "tbsim.learning.traces",
    "tbsim.learning.rows",
    "tbsim.controllers.learning.adapters",
    # the game's per-step helpers and SchemaDemo (issue 14, per-step path)
    "tbsim.geometry.units",
    "tbsim.objects.robot",
    "tbsim.controllers.soccer.jsemantics",
    "tbsim.controllers.soccer.schemademo",
    "tbsim.kernel.kernel",
    # -- the learning scenarios' referees and controllers (issue 14, learning round 2):
    #    untyped, so their per-step code runs without the interpreter --
    "tbsim.scenarios.referee",
    "tbsim.scenarios.interception",
    "tbsim.scenarios.shooting",
    "tbsim.controllers.learning.base",
    "tbsim.controllers.learning.interceptor",
    "tbsim.controllers.learning.shooter",
    "tbsim.controllers.learning.goalie",
    # -- the other stock teams (issue 14, the stock teams): untyped, so their per-step code
    #    runs without the interpreter --
    "tbsim.controllers.soccer.brianteam",
    "tbsim.controllers.soccer.brispec",
    "tbsim.controllers.soccer.cdteamhetero",
    "tbsim.controllers.soccer.commteam",
    "tbsim.controllers.soccer.daveheterog",
    "tbsim.controllers.soccer.doogheterog",
    "tbsim.controllers.soccer.dooghomog",
    "tbsim.controllers.soccer.dteam",
    "tbsim.controllers.soccer.femmebotsheterog",
    "tbsim.controllers.soccer.gotoball",
    "tbsim.controllers.soccer.junteamheterog",
    "tbsim.controllers.soccer.kechze",
    "tbsim.controllers.soccer.loneforwardteamhomog",
    "tbsim.controllers.soccer.mattihetero",
    "tbsim.controllers.soccer.permhomog",
    "tbsim.controllers.soccer.schemanewhetero",
    "tbsim.controllers.soccer.sibheterog",
)


def pure_python_requested() -> bool:
    """True when ``TBSIM_PURE_PYTHON`` asks for the interpreted twins of the compiled modules."""
    return os.environ.get(PURE_PYTHON_ENV, "").strip() not in ("", "0")


class _PureSourceFinder:
    """Loads a compiled module's ``.py`` source instead of its extension (``TBSIM_PURE_PYTHON``)."""

    def find_spec(self, fullname: str, path: Any = None, target: Any = None) -> Any:
        if fullname not in COMPILED_MODULES or not path:
            return None
        import importlib.util

        leaf = fullname.rpartition(".")[2] + ".py"
        for entry in path:
            source = os.path.join(entry, leaf)
            if os.path.isfile(source):
                return importlib.util.spec_from_file_location(fullname, source)
        return None


if pure_python_requested() and not any(isinstance(f, _PureSourceFinder) for f in sys.meta_path):
    sys.meta_path.insert(0, _PureSourceFinder())


def _module_origin(name: str) -> str:
    """The file ``import name`` loads, found as the import system finds it but without running any
    module (so asking which build runs imports neither the learning library nor numpy)."""
    module = sys.modules.get(name)
    if module is not None:
        return getattr(module, "__file__", None) or ""
    spec = _module_spec(name)
    return (spec.origin or "") if spec is not None else ""


def _module_spec(name: str) -> Any:
    """The spec the finders on ``sys.meta_path`` give ``name`` (its parents not imported)."""
    path = None
    if "." in name:
        parent = name.rpartition(".")[0]
        if parent in sys.modules:
            path = getattr(sys.modules[parent], "__path__", None)
        else:
            parent_spec = _module_spec(parent)
            path = parent_spec.submodule_search_locations if parent_spec is not None else None
        if path is None:
            return None
    for finder in sys.meta_path:
        find_spec = getattr(finder, "find_spec", None)
        spec = find_spec(name, path) if find_spec is not None else None
        if spec is not None:
            return spec
    return None


def compiled_modules() -> list[str]:
    """The modules of :data:`COMPILED_MODULES` that run compiled in this process (by where each
    would be loaded from; none is imported)."""
    import importlib.machinery

    suffixes = tuple(importlib.machinery.EXTENSION_SUFFIXES)
    return [name for name in COMPILED_MODULES if _module_origin(name).endswith(suffixes)]


def build() -> str:
    """Which build this process runs, for ``tbsim --version`` and run summaries.

    ``"compiled build"`` when every compiled extension is in use, else ``"pure-Python build: "``
    (or ``"partly compiled build: "``) and the reason.
    """
    from tbsim.jmath import _selftest, fdlibm

    if pure_python_requested():
        return f"pure-Python build: {PURE_PYTHON_ENV} is set"
    compiled = compiled_modules()
    math_ok = fdlibm.IMPLEMENTATION == "compiled"
    if math_ok and len(compiled) == len(COMPILED_MODULES):
        return "compiled build"
    missing = [name for name in COMPILED_MODULES if name not in compiled]
    reasons = ([] if math_ok else [_selftest.status.partition(": ")[2] or "no compiled fdlibm"]) + (
        [f"{len(missing)} of {len(COMPILED_MODULES)} modules interpreted ({', '.join(missing)})"]
        if missing else [])
    kind = "partly compiled" if math_ok or compiled else "pure-Python"
    return f"{kind} build: {'; '.join(reasons)}"


def __getattr__(name: str) -> Any:
    target = _API.get(name)
    if target is None:
        raise AttributeError(f"module 'tbsim' has no attribute {name!r}")
    import importlib

    module, _, attr = target.partition(":")
    value = getattr(importlib.import_module(module), attr)
    globals()[name] = value
    return value

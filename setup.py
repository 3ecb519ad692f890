"""tbsim's compiled extensions, built by ``pip install .``; every other packaging fact is in setup.cfg.

Two kinds: the C fdlibm (``tbsim/jmath/_cfdlibm.c``) and the per-step path, compiled by Cython from
the very ``.py`` files that run interpreted, with the static types in the ``.pxd`` files beside
them (Cython's augmenting declarations). The extensions only speed tbsim up: each has a pure-Python
twin that gives the same bits. So a failed extension build (no C compiler, no Python headers, no
Cython) is a warning, and the package installs pure Python for it. The C flags keep IEEE double arithmetic exact (no FMA contraction, no excess precision,
no fast-math), which the Java-exact games depend on; the C source refuses to compile without them.
build_ext also writes lark's tables for the .dsc grammar (``tbsim/dsc/dsc_parser.pickle``), which a
run loads instead of building them; they are optional in the same way.
"""

from __future__ import annotations

import os
import shutil
import sys
from collections.abc import Callable

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

#: GCC and Clang: each double operation rounded on its own (Clang ignores the last flag, with a warning).
IEEE_FLAGS_UNIX = ["-O2", "-fno-fast-math", "-ffp-contract=off", "-fexcess-precision=standard"]
#: MSVC: /fp:precise never contracts to FMA unless /fp:contract is given; x64 has no x87 excess precision.
IEEE_FLAGS_MSVC = ["/O2", "/fp:precise"]


class IeeeBuildExt(build_ext):
    """build_ext with the IEEE flags of the compiler in use, and failures that only warn; it also
    writes lark's tables for the .dsc grammar (see :func:`write_parser_tables`)."""

    def run(self) -> None:
        super().run()
        # pip install -e: beside the sources (tbsim.dsc is not remapped), like the extensions
        root = os.path.dirname(os.path.abspath(__file__)) if self.inplace else self.build_lib
        write_parser_tables(os.path.join(root, "tbsim", "dsc"), self.warn)

    def build_extension(self, ext: Extension) -> None:
        flags = IEEE_FLAGS_MSVC if self.compiler.compiler_type == "msvc" else IEEE_FLAGS_UNIX
        ext.extra_compile_args = [*flags, *ext.extra_compile_args]
        try:
            super().build_extension(ext)
        except Exception as exc:  # noqa: BLE001 - any failure: install the pure-Python twin instead
            self.warn(f"tbsim: building {ext.name} failed ({exc}); installing pure Python for it")


def write_parser_tables(folder: str, warn: Callable[[str], None]) -> None:
    """Serialise the .dsc parser (lark's tables for tbsim/dsc/dsc.lark) into ``folder``, so
    that a run loads it (~8 ms) instead of building it (~50 ms); without it tbsim builds it."""
    import importlib.util

    spec = importlib.util.spec_from_file_location(
        "_tbsim_dsc_grammar", os.path.join(os.path.dirname(os.path.abspath(__file__)), "tbsim", "dsc", "grammar.py"))
    try:
        grammar = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(grammar)
        os.makedirs(folder, exist_ok=True)
        grammar.save_parser(os.path.join(folder, grammar.SERIALISED_NAME))
    except Exception as exc:  # noqa: BLE001 - e.g. lark missing at build time: built at run time
        warn(f"tbsim: writing the .dsc parser tables failed ({exc}); tbsim builds them per run")


def compiled_modules() -> list[str]:
    """The modules Cython compiles: ``tbsim.COMPILED_MODULES``, read from ``tbsim/__init__.py``
    without importing the package (one list, which the run-time build report also uses)."""
    import ast

    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "tbsim", "__init__.py")
    with open(path, encoding="utf-8") as f:
        tree = ast.parse(f.read())
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", "") == "COMPILED_MODULES"
                                                for t in node.targets):
            return list(ast.literal_eval(node.value))
    raise RuntimeError("tbsim/__init__.py defines no COMPILED_MODULES")


CYTHON_MODULES = compiled_modules()

#: Where setup.cfg maps packages from (tbsim.controllers lives in controllers/ in the checkout).
MAPPED = {"tbsim.controllers.": "controllers/"}


def source_of(module: str) -> str:
    """The .py file of a module in the checkout."""
    for prefix, folder in MAPPED.items():
        if module.startswith(prefix):
            return folder + module[len(prefix):].replace(".", "/") + ".py"
    return module.replace(".", "/") + ".py"


def stage_declarations(root: str) -> str:
    """Copy the mapped packages' .pxd files under ``root`` in the installed layout, so that a
    ``cimport tbsim.controllers...`` finds them; returns ``root``."""
    for module in CYTHON_MODULES:
        source = source_of(module)
        if source.startswith(tuple(MAPPED.values())):
            target = os.path.join(root, *module.split(".")) + ".pxd"
            os.makedirs(os.path.dirname(target), exist_ok=True)
            shutil.copyfile(source[:-3] + ".pxd", target)
            parts = module.split(".")
            for i in range(1, len(parts)):  # package markers for Cython's search
                marker = os.path.join(root, *parts[:i], "__init__.pxd")
                if not os.path.exists(marker):
                    open(marker, "w").close()
    return root

EXTENSIONS = [
    Extension(
        "tbsim.jmath._cfdlibm",
        sources=["tbsim/jmath/_cfdlibm.c"],
        depends=["tbsim/jmath/_cfdlibm_trig.c", "tbsim/jmath/_cfdlibm_inverse.c", "tbsim/jmath/_jm_api.h"],
        libraries=[] if sys.platform == "win32" else ["m"],
        optional=True,
    ),
]



def cython_extensions() -> list[Extension]:
    """The Cython modules as C extensions, or none (with a warning) when Cython is missing."""
    try:
        from Cython.Build import cythonize
    except ImportError:
        print("tbsim: Cython is not installed; the per-step path installs as pure Python", file=sys.stderr)
        return []
    modules = [Extension(name, [source_of(name)], include_dirs=["."], depends=["tbsim/jmath/_jm_api.h"],
                         optional=True) for name in CYTHON_MODULES]
    try:
        return cythonize(
            modules,
            build_dir="build/cython",
            include_path=[".", stage_declarations("build/cython-pxd")],
            language_level=3,
            # Python semantics where they differ from C's (division by zero raises, negative
            # indices wrap, None where a typed object is expected raises); types come from the
            # .pxd files only, never from the annotations.
            compiler_directives={"annotation_typing": False, "binding": True, "nonecheck": True},
            quiet=True,
        )
    except Exception as exc:  # noqa: BLE001 - a Cython error: install those modules pure
        print(f"tbsim: Cython failed ({exc}); the per-step path installs as pure Python", file=sys.stderr)
        return []


setup(ext_modules=[*EXTENSIONS, *cython_extensions()], cmdclass={"build_ext": IeeeBuildExt})

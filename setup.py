"""tbsim's compiled extensions, built by ``pip install .``; every other packaging fact is in setup.cfg.

The extensions only speed tbsim up: each has a pure-Python twin that gives the same bits. So a
failed extension build (no C compiler, no Python headers) is a warning, and the package installs
pure Python. The C flags keep IEEE double arithmetic exact (no FMA contraction, no excess precision,
no fast-math), which the Java-exact games depend on; the C source refuses to compile without them.
"""

from __future__ import annotations

import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

#: GCC and Clang: each double operation rounded on its own (Clang ignores the last flag, with a warning).
IEEE_FLAGS_UNIX = ["-O2", "-fno-fast-math", "-ffp-contract=off", "-fexcess-precision=standard"]
#: MSVC: /fp:precise never contracts to FMA unless /fp:contract is given; x64 has no x87 excess precision.
IEEE_FLAGS_MSVC = ["/O2", "/fp:precise"]


class IeeeBuildExt(build_ext):
    """build_ext with the IEEE flags of the compiler in use, and failures that only warn."""

    def build_extension(self, ext: Extension) -> None:
        flags = IEEE_FLAGS_MSVC if self.compiler.compiler_type == "msvc" else IEEE_FLAGS_UNIX
        ext.extra_compile_args = [*flags, *ext.extra_compile_args]
        try:
            super().build_extension(ext)
        except Exception as exc:  # noqa: BLE001 - any failure: install the pure-Python twin instead
            self.warn(f"tbsim: building {ext.name} failed ({exc}); installing pure Python for it")


EXTENSIONS = [
    Extension(
        "tbsim.jmath._cfdlibm",
        sources=["tbsim/jmath/_cfdlibm.c"],
        depends=["tbsim/jmath/_cfdlibm_trig.c", "tbsim/jmath/_cfdlibm_inverse.c"],
        libraries=[] if sys.platform == "win32" else ["m"],
        optional=True,
    ),
]

setup(ext_modules=EXTENSIONS, cmdclass={"build_ext": IeeeBuildExt})

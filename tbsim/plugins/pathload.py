"""``--path DIR``: control systems from modules in directories the user named explicitly.

The analogue of Java's class path. A name ``pkg.mod.Class`` is looked for as
``DIR/pkg/mod.py`` (or ``DIR/pkg/mod/__init__.py``) defining ``Class``; a bare name ``Class`` as
``DIR/Class.py`` defining ``Class`` (Java's default package: one class per file of its name).
Nothing outside those directories is imported, and names are checked to be plain identifiers
so that a .dsc cannot reach ``os.system`` or walk out of the directory.
"""

from __future__ import annotations

import importlib.util
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from types import ModuleType

from tbsim.errors import TbsimError


class PathLoader:
    def __init__(self, paths: Sequence[str]) -> None:
        self.paths = [Path(p) for p in paths]
        for p in self.paths:
            if not p.is_dir():
                raise TbsimError(f"--path {p}: not a directory")
        self._modules: dict[Path, ModuleType] = {}

    def __call__(self, kind: str, name: str) -> Callable[[], object] | None:
        parts = name.split(".")
        if not all(part.isidentifier() for part in parts):
            return None
        if len(parts) == 1:
            module_parts, attr = parts, parts[0]
        else:
            module_parts, attr = parts[:-1], parts[-1]
        for base in self.paths:
            file = base.joinpath(*module_parts).with_suffix(".py")
            if not file.is_file():
                file = base.joinpath(*module_parts, "__init__.py")
                if not file.is_file():
                    continue
            module = self._load(file, base, module_parts)
            obj = getattr(module, attr, None)
            if obj is not None and isinstance(obj, type):
                return obj
        return None

    def _load(self, file: Path, base: Path, module_parts: list[str]) -> ModuleType:
        file = file.resolve()
        if file in self._modules:
            return self._modules[file]
        modname = "tbsim_path_" + "_".join(module_parts) + f"_{abs(hash(str(base))) % 10**8}"
        spec = importlib.util.spec_from_file_location(modname, file)
        assert spec is not None and spec.loader is not None
        module = importlib.util.module_from_spec(spec)
        sys.modules[modname] = module
        try:
            spec.loader.exec_module(module)
        except Exception as exc:
            del sys.modules[modname]
            raise TbsimError(f"--path module {file} failed to import: {exc!r}") from exc
        self._modules[file] = module
        return module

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

from tbsim.errors import TbsimError, exception_text


def _wrong_kind(cls: type, kind: str) -> str | None:
    """What ``cls`` is, if it cannot serve as ``kind`` (None if it can): a control system named
    on an ``object`` line would otherwise be called with an object's arguments."""
    # by name: the plugins layer does not import the kernel (docs/architecture.md)
    is_control = any(c.__name__ == "ControlSystem" and c.__module__ == "tbsim.kernel.control"
                     for c in cls.__mro__)
    if kind == "control":
        return None if is_control else "not a control system"
    if is_control:
        return "a control system"
    if not (callable(getattr(cls, "init", None)) and callable(getattr(cls, "step", None))):
        return "not a simulated object (it has no init() and step())"
    if kind == "robot" and not getattr(cls, "is_robot", False):
        return "a simulated object that is not a robot (is_robot is false)"
    return None


class PathLoader:
    def __init__(self, paths: Sequence[str]) -> None:
        self.paths = [Path(p) for p in paths]
        for p in self.paths:
            if not p.is_dir():
                raise TbsimError(f"--path {p}: not a directory")
        self._modules: dict[Path, ModuleType] = {}
        #: (kind, name) -> what the class found is, when it is not of the kind asked for
        self.conflicts: dict[tuple[str, str], str] = {}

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
                wrong = _wrong_kind(obj, kind)
                if wrong is None:
                    return obj
                self.conflicts[(kind, name)] = wrong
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
        except (Exception, SystemExit) as exc:
            del sys.modules[modname]
            raise TbsimError(
                f"--path module {file} failed to import: {type(exc).__name__}: {exception_text(exc)}"
            ) from None
        self._modules[file] = module
        return module

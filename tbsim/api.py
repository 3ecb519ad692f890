"""tbsim's Python API: load a scene, run it, or build a kernel to step it yourself.

The command line is a thin layer over these functions::

    import tbsim

    scene = tbsim.load("descriptions/robocup.dsc")          # a frozen Scene (warnings in .warnings)
    result = tbsim.run(scene, seed=3, west="BasicTeam")       # a RunResult dataclass
    print(result.trials[0].report["west"], result.to_json())

    kernel = tbsim.make_kernel(scene, seed=3, east="Kechze")  # or tbsim.Kernel(scene, seed=3)
    kernel.step()                                             # builds trial 0, runs one step
    result = kernel.run()                                     # plays on to the end

Nothing here prints or reads ``sys.argv``; errors are :class:`tbsim.errors.TbsimError` with the
position in the .dsc. Each kernel owns its run (:class:`tbsim.RunContext`): any number of them
can live in one process without sharing state.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from tbsim.dsc.model import Scene
    from tbsim.kernel.kernel import Kernel
    from tbsim.kernel.results import RunResult

__all__ = ["load", "make_kernel", "option_strings", "run"]



def load(path: str | os.PathLike[str], *, strict: bool = False, block_comments: bool = False,
         skip_extra_args: bool = False) -> "Scene":
    """Parse a .dsc file into a :class:`~tbsim.dsc.Scene` (``strict``: warnings are errors;
    ``block_comments``: ``/* */`` are comments; ``skip_extra_args``: extra numbers are skipped)."""
    from tbsim import dsc

    return dsc.load(path, strict=strict, block_comments=block_comments,
                    skip_extra_args=skip_extra_args)


def option_strings(options: Mapping[str, Any] | Iterable[tuple[str, Any]] | None) -> dict[str, str]:
    """Options as control systems receive them: strings (booleans as ``true``/``false``)."""
    items = options.items() if isinstance(options, Mapping) else (options or ())
    out: dict[str, str] = {}
    for key, value in items:
        out[str(key)] = ("true" if value else "false") if isinstance(value, bool) else str(value)
    return out


def make_kernel(
    scene: "Scene | str | os.PathLike[str]",
    *,
    seed: int | None = None,
    timeout: int | None = None,
    trials: int | None = None,
    math: str = "exact",
    west: str | None = None,
    east: str | None = None,
    options: Mapping[str, Any] | None = None,
    paths: Sequence[str] = (),
    plugins: Iterable[object] = (),
) -> "Kernel":
    """A :class:`~tbsim.Kernel` for ``scene`` (a Scene or a .dsc path), ready to step or run.

    ``west``/``east`` replace the control system of every robot on that side (x < 0 in the file
    is West); ``options`` are what ``--set`` gives; ``paths`` are ``--path`` directories;
    ``plugins`` are extra plugin objects (modules or instances with ``@hookimpl`` functions).
    An option value of the wrong type for a class that declares the option raises
    :class:`~tbsim.errors.TbsimError`, as ``--set`` does on the command line.
    """
    kernel = build_kernel(scene, seed=seed, timeout=timeout, trials=trials, math=math, west=west,
                          east=east, options=options, paths=paths, plugins=plugins)
    if options:
        from tbsim.errors import raise_all
        from tbsim.kernel.option_check import check_options

        report = check_options(kernel.scene, kernel.registry, option_strings(options),
                               label="option")
        raise_all(report.errors)
    return kernel


def build_kernel(
    scene: "Scene | str | os.PathLike[str]",
    *,
    seed: int | None = None,
    timeout: int | None = None,
    trials: int | None = None,
    math: str = "exact",
    west: str | None = None,
    east: str | None = None,
    options: Mapping[str, Any] | None = None,
    paths: Sequence[str] = (),
    plugins: Iterable[object] = (),
) -> "Kernel":
    """:func:`make_kernel` without its option check (the command line checks ``--set`` itself,
    printing its warnings and naming ``--set`` in its messages)."""
    from tbsim.kernel.kernel import Kernel
    from tbsim.plugins import build_registry, make_plugin_manager

    if isinstance(scene, (str, os.PathLike)):
        scene = load(scene)
    if west or east:
        from tbsim.batch.specs import with_teams

        scene = with_teams(scene, west, east)
    pm = make_plugin_manager(plugins)
    registry = build_registry(pm, paths=tuple(os.fspath(p) for p in paths))
    return Kernel(scene, registry=registry, plugin_manager=pm, math=math, seed=seed,
                  timeout=timeout, trials=trials, options=option_strings(options))


def run(scene: "Scene | str | os.PathLike[str]", **settings: Any) -> "RunResult":
    """Play every trial of ``scene`` headless and return the :class:`~tbsim.RunResult`;
    ``settings`` are :func:`make_kernel`'s keywords (``seed=3, west="BasicTeam"``, ...)."""
    return make_kernel(scene, **settings).run()

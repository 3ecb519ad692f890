"""tbsim's plugin system, on pluggy.

* Built-in objects and stock teams are plugins like any other (:data:`BUILTIN_PLUGINS`).
* Installed packages join through the ``tbsim.plugins`` entry-point group; set
  ``TBSIM_DISABLE_PLUGIN_AUTOLOAD=1`` to skip them.
* ``--path DIR`` (repeatable) lets modules in DIR provide control systems, like Java's class path.

A plugin module implements hooks from :mod:`tbsim.plugins.hookspecs` with :data:`hookimpl`::

    from tbsim.plugins import hookimpl

    @hookimpl
    def tbsim_register(register):
        register("control", "myteams.Striker", Striker)
"""

from __future__ import annotations

import importlib
import os
import sys
from collections.abc import Iterable, Iterator, Mapping, Sequence

import pluggy

from tbsim.plugins import hookspecs
from tbsim.plugins.registry import Registration, Registry

hookimpl = pluggy.HookimplMarker("tbsim")

ENTRY_POINT_GROUP = "tbsim.plugins"
AUTOLOAD_ENV = "TBSIM_DISABLE_PLUGIN_AUTOLOAD"

#: Modules registered before any third-party plugin, in this order.
BUILTIN_PLUGINS = (
    "tbsim.soccer.builtins",
    "tbsim.forage.builtins",
    "tbsim.ctf.builtins",
    "tbsim.network.builtins",
    "tbsim.cye.builtins",
    "tbsim.controllers.soccer.stock",
    "tbsim.controllers.forage.stock",
    "tbsim.roads.builtins",
    "tbsim.controllers.roads.stock",
    "tbsim.controllers.book.stock",
    "tbsim.controllers.walls.stock",
    "tbsim.controllers.ctf.stock",
    "tbsim.controllers.network.stock",
    "tbsim.controllers.cye.stock",
    "tbsim.controllers.learning.plugin",
    "tbsim.controllers.hybrid.plugin",
)

__all__ = [
    "AUTOLOAD_ENV",
    "BUILTIN_PLUGINS",
    "ENTRY_POINT_GROUP",
    "LazyClasses",
    "Registration",
    "Registry",
    "build_registry",
    "hookimpl",
    "lazy",
    "make_plugin_manager",
    "may_have_entry_points",
]


class lazy:  # noqa: N801 - used like a function in register() calls
    """A factory that imports ``"package.module:Class"`` on first use.

    Plugins register with it so that listing or resolving names does not import heavy modules
    (numpy, a team's dependencies) for classes a scene does not use::

        register("control", "LearningShooter", lazy("tbsim.controllers.learning.shooter:LearningShooter"))
    """

    __slots__ = ("target", "_cls")

    def __init__(self, target: str) -> None:
        self.target = target
        self._cls = None

    def resolve(self) -> type:
        if self._cls is None:
            module, _, attr = self.target.partition(":")
            self._cls = getattr(importlib.import_module(module), attr)
        return self._cls

    def __call__(self) -> object:
        return self.resolve()()

    def __repr__(self) -> str:
        return f"lazy({self.target!r})"


class LazyClasses(Mapping[str, type]):
    """A name → class table whose classes are imported on first look-up (``"module:Class"``).

    A plugin keeps its table of stock classes with it (``STOCK_TEAMS["BasicTeam"]`` is the class)
    and registers :meth:`factory` of each name, so that importing the plugin imports none of them.
    """

    __slots__ = ("_factories",)

    def __init__(self, targets: Mapping[str, str]) -> None:
        self._factories = {name: lazy(target) for name, target in targets.items()}

    def __getitem__(self, name: str) -> type:
        return self._factories[name].resolve()

    def __iter__(self) -> Iterator[str]:
        return iter(self._factories)

    def __len__(self) -> int:
        return len(self._factories)

    def factory(self, name: str) -> lazy:
        """The lazy factory to register for ``name`` (one per name: aliases share it)."""
        return self._factories[name]


def make_plugin_manager(
    extra_plugins: Iterable[object] = (), autoload: bool | None = None
) -> pluggy.PluginManager:
    """A plugin manager with the built-ins, entry-point plugins (unless disabled) and extras."""
    pm = pluggy.PluginManager("tbsim")
    pm.add_hookspecs(hookspecs)
    for name in BUILTIN_PLUGINS:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name != name:
                raise
            continue
        pm.register(module, name=name)
    if autoload is None:
        autoload = os.environ.get(AUTOLOAD_ENV, "") in ("", "0")
    if autoload and may_have_entry_points(ENTRY_POINT_GROUP):
        pm.load_setuptools_entrypoints(ENTRY_POINT_GROUP)
    for plugin in extra_plugins:
        pm.register(plugin)
    return pm


def may_have_entry_points(group: str) -> bool:
    """False only when no installed distribution can declare an entry point in ``group``.

    ``importlib.metadata`` costs ~40 ms to import, more than the rest of the registry, and most
    runs have no third-party plugin. This reads the same places it would (``*.dist-info`` and
    ``*.egg-info`` directories, and ``.egg`` directories' ``EGG-INFO``, on ``sys.path``) and only
    says "none" when every ``entry_points.txt`` there lacks the group's name. A path entry it cannot
    list as a directory (a zip file) or a metadata finder other than the standard one sends the
    caller to the full scan.
    """
    from importlib.machinery import PathFinder

    for finder in sys.meta_path:
        if finder is not PathFinder and hasattr(finder, "find_distributions"):
            return True
    for entry in sys.path:
        root = str(entry) or "."
        try:
            children = os.listdir(root)
        except NotADirectoryError:
            return True  # a zip on the path: let importlib.metadata read it
        except OSError:
            continue
        egg = root.lower().endswith(".egg")
        for child in children:
            low = child.lower()
            if low.endswith((".dist-info", ".egg-info")) or (egg and low == "egg-info"):
                try:
                    with open(os.path.join(root, child, "entry_points.txt"), encoding="utf-8",
                              errors="replace") as fh:
                        if group in fh.read():
                            return True
                except OSError:
                    continue
    return False


def _origin(pm: pluggy.PluginManager, plugin: object) -> str:
    name = pm.get_name(plugin) or getattr(plugin, "__name__", repr(plugin))
    for dist_plugin, dist in pm.list_plugin_distinfo():
        if dist_plugin is plugin:
            return f"{dist.project_name} {dist.version} (entry point {name})"
    if name in BUILTIN_PLUGINS:
        return f"built-in ({name})"
    return name


def build_registry(
    pm: pluggy.PluginManager | None = None, paths: Sequence[str] = ()
) -> Registry:
    """Fill a registry from every plugin's ``tbsim_register`` (and ``--path`` directories)."""
    if pm is None:
        pm = make_plugin_manager()
    registry = Registry()
    for impl in reversed(pm.hook.tbsim_register.get_hookimpls()):
        registry.set_origin(_origin(pm, impl.plugin))
        impl.function(register=registry.register)
    registry.set_origin("<api>")
    if paths:
        from tbsim.plugins.pathload import PathLoader

        registry.path_loader = PathLoader(paths)
    registry.plugin_manager = pm  # type: ignore[attr-defined]
    return registry

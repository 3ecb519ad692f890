"""The plumbing every tbsim environment shares: scenes, the registry, one kernel trial to drive.

An environment never steps physics itself. It owns a :class:`KernelSession` — a
:class:`tbsim.kernel.Kernel` built exactly as ``tbsim run`` / ``tbsim learn`` build one (same
loader, same seed counter, same options) — and calls ``Kernel.step()``, which runs every control
system and then every object's physics in file order. The only difference from a native run is
which control system some robot lines name (see :mod:`tbsim.envs.external`).
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Mapping, Sequence
from typing import Any

from tbsim.api import option_strings
from tbsim.envs.external import (
    EXTERNAL_CONTROL_NAMES,
    ExternalControl,
    external_learner_class,
)
from tbsim.errors import TbsimError

__all__ = [
    "KernelSession",
    "env_registry",
    "external_learner_name",
    "load_scene",
    "option_strings",
    "resolve_control",
    "scene_has_referee",
    "scene_path",
    "with_control",
]

_REGISTRIES: dict[tuple[str, ...], Any] = {}


def env_registry(paths: Sequence[str] = ()) -> Any:
    """The registry the environments build worlds with: built-ins and plugins, ``--path``
    directories ``paths`` (as ``tbsim run --path``), plus the external controls. Built once
    per ``paths`` and process."""
    key = tuple(os.fspath(p) for p in paths)
    registry = _REGISTRIES.get(key)
    if registry is None:
        from tbsim.plugins import build_registry

        registry = build_registry(paths=key)
        registry.set_origin("tbsim.envs")
        registry.register("control", EXTERNAL_CONTROL_NAMES[0], ExternalControl,
                          aliases=EXTERNAL_CONTROL_NAMES[1:])
        registry.set_origin("<api>")
        _REGISTRIES[key] = registry
    return registry


def _resolved(factory: Any) -> Any:
    resolve = getattr(factory, "resolve", None)  # tbsim.plugins.lazy
    return resolve() if callable(resolve) else factory


def resolve_control(name: str, paths: Sequence[str] = ()) -> Any:
    """The class a .dsc control name stands for (None if no plugin registers it); lazily
    registered classes (:class:`tbsim.plugins.lazy`) are imported."""
    return _resolved(env_registry(paths).lookup("control", name))


def scene_has_referee(scene: Any, paths: Sequence[str] = ()) -> bool:
    """Whether the scene has an episode referee object (a learning scenario)."""
    from tbsim.dsc import ObjectEntity

    registry = env_registry(paths)
    for e in scene.entities:
        if isinstance(e, ObjectEntity):
            cls = _resolved(registry.lookup("object", e.class_name))
            if getattr(cls, "is_episode_referee", False):
                return True
    return False


def external_learner_name(native_name: str, paths: Sequence[str] = ()) -> str:
    """Register (once) and name the external subclass of the learning controller ``native_name``."""
    registry = env_registry(paths)
    name = f"tbsim.envs.External[{native_name}]"
    if registry.lookup("control", name) is None:
        registry.register("control", name,
                          external_learner_class(resolve_control(native_name, paths)))
    return name


def scene_path(name: str) -> str:
    """A .dsc path; a bare name such as ``shooting`` means the shipped ``descriptions/`` file."""
    if os.path.exists(name):
        return name
    import tbsim.descriptions

    shipped = os.path.join(os.path.dirname(tbsim.descriptions.__file__),
                           name if name.endswith(".dsc") else name + ".dsc")
    if os.path.exists(shipped):
        return shipped
    raise TbsimError(f"no such description file: {name} (nor a shipped one of that name)")


def load_scene(scene: Any) -> Any:
    """A parsed scene from a path, a shipped name, or an already loaded Scene."""
    if not isinstance(scene, (str, os.PathLike)):
        return scene
    from tbsim import dsc

    return dsc.load(scene_path(os.fspath(scene)))


def with_control(scene: Any, replacements: Mapping[int, str]) -> Any:
    """The scene with the control class of some robot lines replaced (entity index → name).

    Positions, colours and source positions stay, so errors still point into the file."""
    entities = list(scene.entities)
    for index, name in replacements.items():
        entities[index] = dataclasses.replace(entities[index], control_class=name)
    return dataclasses.replace(scene, entities=tuple(entities))


class KernelSession:
    """One kernel trial of ``scene``: built like a native run, stepped one step at a time."""

    def __init__(self, scene: Any, *, seed: int, options: Mapping[str, str], math: str,
                 timeout: int | None, paths: Sequence[str] = ()) -> None:
        from tbsim.kernel import Kernel

        self.math = math
        self.kernel = Kernel(scene, registry=env_registry(paths), math=math, seed=seed,
                             timeout=timeout, trials=1, options=options)
        self.world = self.kernel.start_trial()
        self.ended = False

    def step(self) -> bool:
        """One simulation step (every control system, then the physics); True if the trial ended
        (the scene's timeout). The kernel computes in its own run's math mode, whatever other
        environments of this process use."""
        ended = self.kernel.step()
        self.ended = ended
        return ended

    @property
    def sim_time(self) -> int:
        """Simulated time (ms) of the last step run."""
        return self.kernel.sim_time

    def controller_of(self, index: int) -> Any:
        """The control system of the robot at entity ``index``."""
        for c in self.world.controllers:
            if c.robot.id == index:
                return c
        raise KeyError(index)

    def close(self) -> None:
        self.kernel.quit()

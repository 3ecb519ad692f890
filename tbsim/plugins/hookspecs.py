"""The hooks a tbsim plugin may implement (all prefixed ``tbsim_``).

``tbsim_register`` is how every name a .dsc can use gets into the registry: built-in objects,
stock teams and third-party plugins all register the same way. The other hooks let observers
(loggers, recorders, referees) follow a run; they cannot change it.
"""

from __future__ import annotations

import pluggy

hookspec = pluggy.HookspecMarker("tbsim")


@hookspec
def tbsim_register(register):  # type: ignore[no-untyped-def]
    """Register names: call ``register(kind, name, factory, aliases=())``.

    ``kind`` is ``"object"`` (simulated objects, also ``linearobject``), ``"robot"`` (robot
    bodies) or ``"control"`` (control systems). ``factory()`` must return a new instance.
    """


@hookspec
def tbsim_scene_loaded(scene, kernel):  # type: ignore[no-untyped-def]
    """A scene was parsed and its world built (ids, seeds, configure() done)."""


@hookspec
def tbsim_trial_start(kernel, trial):  # type: ignore[no-untyped-def]
    """Trial number ``trial`` (0-based) is about to take its first step."""


@hookspec
def tbsim_step_end(kernel):  # type: ignore[no-untyped-def]
    """A step has finished (control and physics); ``kernel.sim_time`` is the step's time."""


@hookspec
def tbsim_trial_end(kernel, trial, result):  # type: ignore[no-untyped-def]
    """Trial ``trial`` ended; ``result`` is its :class:`tbsim.kernel.TrialResult`."""


@hookspec
def tbsim_report_lines(report):  # type: ignore[no-untyped-def]
    """Text lines ``tbsim run`` prints for one trial, from the trial's ``report`` dict.

    Each domain (soccer, forage, ...) formats the keys its own objects put in the report and
    returns a list of lines, or ``None`` when the report holds nothing of its own; the command
    line prints every domain's lines and knows no domain itself.
    """


@hookspec
def tbsim_world_built(world, scene):  # type: ignore[no-untyped-def]
    """Every object, robot and control system of a trial's world exists (ids and seeds given,
    ``init()`` done), before objects ``bind(world)`` and take their load-time zero step.

    A domain completes what its objects share here (soccer sets ``world.ball``) and rejects a
    world its objects cannot run in by raising :class:`tbsim.errors.TbsimError` with the
    position of the offending line (``scene.source_line(pos)`` gives its text). The loader itself
    knows no domain.
    """


@hookspec
def tbsim_game_result(reports):  # type: ignore[no-untyped-def]
    """A whole game's result for a batch row, from its trials' ``report`` dicts (in order).

    A domain whose objects put their keys in the reports returns a dict with any of
    ``west_score``, ``east_score`` (ints) and ``goals`` (``(sim_ms, west, east)`` tuples), or
    ``None`` when the reports hold nothing of its own; ``tbsim batch`` and ``tbsim tournament``
    write what the domains return and know no domain themselves.
    """

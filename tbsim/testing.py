"""Checks for plugin authors: ``check_controller(factory)``, like Gymnasium's ``check_env``.

It plays short games with the control system on each side of the stock field against idle robots
and against itself, and raises ``AssertionError`` with a clear message if the control system
breaks the contract: ``step()`` must return OK, ERROR or DONE, it must not raise, and two games
with the same seed must be identical.
"""

from __future__ import annotations

from tbsim.kernel.control import DONE, ERROR, OK, ControlSystem

_FIELD = """bounds -1.47 1.47 -.8625 .8625
seed {seed}
timeout {timeout}
timestep 50
object EDU.gatech.cc.is.simulation.SocFieldSmallSim 0 0 0 0 x009000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim 2.047 1.4396 0 1.0 x000000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim -2.047 1.4396 0 1.0 x000000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim 2.047 -1.4396 0 1.0 x000000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim -2.047 -1.4396 0 1.0 x000000 x000000 0
object EDU.gatech.cc.is.simulation.GolfBallNoiseSim 0 0 0 0.02 xF0B000 x000000 3
"""
_STOCK_X = (1.2, 0.5, 0.15, 0.15, 0.15)


def soccer_scene_text(west: str, east: str, *, per_side: int = 5, timeout: int = 600000,
                      seed: int = 3) -> str:
    """A stock-layout .dsc (field, corners, noisy ball) with ``per_side`` robots a side.

    With 5 a side it is robocup.dsc's game; larger teams share the stock spots (id % 5), which is
    what TeamBots does too. Used by :func:`check_controller` and the benchmarks.
    """
    lines = [_FIELD.format(timeout=timeout, seed=seed)]
    for i in range(per_side):
        x = -_STOCK_X[i % 5]
        lines.append(f"robot EDU.gatech.cc.is.abstractrobot.SocSmallSim {west} {x} 0 0 xEAEA00 xFFFFFF 1\n")
    for i in range(per_side):
        x = _STOCK_X[i % 5]
        lines.append(f"robot EDU.gatech.cc.is.abstractrobot.SocSmallSim {east} {x} 0 0 xFF0000 x0000FF 2\n")
    return "".join(lines)


def check_controller(factory: type[ControlSystem], *, timeout: int = 20000, math: str = "fast") -> dict:
    """Play the control-system class ``factory`` on both sides; return the results, or raise AssertionError."""
    from tbsim import dsc
    from tbsim.kernel import ControllerError, Kernel
    from tbsim.plugins import build_registry, make_plugin_manager

    sample = factory()
    assert isinstance(sample, ControlSystem), (
        f"{factory!r}() returned {type(sample).__name__}, not a tbsim ControlSystem"
    )

    class _Checked(factory):  # type: ignore[misc, valid-type]
        def step(self):  # type: ignore[no-untyped-def]
            status = super().step()
            assert status in (OK, ERROR, DONE), f"step() returned {status!r}, not OK, ERROR or DONE"
            return status

    registry = build_registry(make_plugin_manager(autoload=False))
    registry.register("control", "__checked__", _Checked)
    out = {}
    for label, west, east in (("west", "__checked__", "ControlSystemSS"),
                              ("east", "ControlSystemSS", "__checked__"),
                              ("self", "__checked__", "__checked__")):
        scene = dsc.parse_text(soccer_scene_text(west, east, timeout=timeout), f"<check_controller {label}>")
        try:
            a = Kernel(scene, registry=registry, math=math).run().to_json_dict()
            b = Kernel(scene, registry=registry, math=math).run().to_json_dict()
        except ControllerError as exc:
            raise AssertionError(f"playing {label}: {exc.format()}") from exc
        assert a == b, f"two games with the same seed differ ({label}): {a} != {b}"
        out[label] = a["trials"][0]
    return out

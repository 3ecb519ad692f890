"""The external control system: how environments inject actions (needs no extra)."""

from __future__ import annotations

import numpy as np
import pytest

from tbsim.envs import ExternalControl
from tbsim.envs.external import Command


def test_external_control_applies_commands_and_kicks_only_when_possible():
    from tbsim.envs.session import KernelSession, load_scene, with_control

    scene = load_scene("robocup")
    scene = with_control(scene, {6: "ExternalControl"})  # west_0
    s = KernelSession(scene, seed=1, options={}, math="exact", timeout=None)
    c = s.controller_of(6)
    assert isinstance(c, ExternalControl)
    robot = c.robot
    c.command = Command(1.0, 1.0, True)
    s.step()
    assert robot.desired_heading == pytest.approx(1.0) and robot.desired_speed == 1.0
    assert c.kicks == 0 and c.command.kick  # ball out of reach: no kick, request kept
    ball = s.world.ball
    from tbsim.scenarios.placement import place_ball

    kx = robot.x + 0.07 * np.cos(robot.st)
    ky = robot.y + 0.07 * np.sin(robot.st)
    place_ball(ball, kx, ky, 1)
    s.step()
    assert c.kicks == 1 and not c.command.kick and ball.vr > 0.3

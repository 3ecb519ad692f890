"""Putting the ball and robots where an episode starts, as a fresh trial would have them.

A referee that runs many episodes in one kernel trial must leave no trace of the previous episode
in the state the physics reads. These helpers set *every* such field of ``SocSmallSim`` and
``GolfBallSim`` (position, steering vector, commanded heading and speed, velocity, the ball's
referee clocks and noise generator), so an episode depends only on its start state and seed, and a
resumed run is bit-identical to an uninterrupted one. They touch the simulators' internal fields,
kept in one place here: the physics code itself is unchanged.
"""

from __future__ import annotations

from math import sqrt

from tbsim import jmath as jm
from tbsim.geometry.units import clip_rad
from tbsim.geometry.vec2 import Vec2
from tbsim.jrandom import JavaRandom
from tbsim.soccer.ball import PLAY, SHOT_CLOCK

__all__ = ["place_robot", "place_ball", "launch_ball", "ball_speed"]


def place_robot(robot, x: float, y: float, heading: float) -> None:  # type: ignore[no-untyped-def]
    """Robot centre at (x, y), facing ``heading`` (radians), stopped."""
    robot.x = float(x)
    robot.y = float(y)
    robot.sr = 1.0  # the steering vector's length: fixed, so later bits never depend on history
    robot.reset_steer_heading(heading)
    robot.desired_heading = clip_rad(heading)
    robot.desired_speed = 0.0
    robot.vx = robot.vy = robot.vr = 0.0
    robot.vt = robot.st
    robot.trail.clear()


def place_ball(ball, x: float, y: float, noise_seed: int) -> None:  # type: ignore[no-untyped-def]
    """Ball centre at (x, y), at rest, in play, with fresh referee clocks and noise generator."""
    ball.x = float(x)
    ball.y = float(y)
    ball._p_reset = False
    ball._pt_dirty = True
    ball._pt = 0.0
    ball.vx = 0.0
    ball.vy = 0.0
    ball.vt = 0.0
    ball.vr = 0.0
    ball._v_synced = True
    ball.state = PLAY
    ball.shotclock = SHOT_CLOCK
    ball.avg = 0.0
    ball.rando = JavaRandom(noise_seed)


def launch_ball(ball, speed: float, heading: float) -> None:  # type: ignore[no-untyped-def]
    """Kick the ball from where it lies: a push of ``speed`` m/s along ``heading``, through the
    ball's own ``push`` (so GolfBallNoiseSim adds its U[0, 0.1) rad kick noise)."""
    ball.push(Vec2(0.0, 0.0), Vec2(speed * jm.cos(heading), speed * jm.sin(heading)))


def ball_speed(ball) -> float:  # type: ignore[no-untyped-def]
    return sqrt(ball.vx * ball.vx + ball.vy * ball.vy)

"""The learning shooter: chooses one of 19 kick directions; a fixed aim-and-kick behaviour
carries it out (spec ``learning.md`` §1.3, DEFAULT).

Every step, for the kick heading θ = bearing(ball → goal centre) + offset[action]:

1. *approach*: drive to the point 0.08 m behind the ball on the kick line (turning first: the
   robot moves only along its heading, turning at most 2π rad/s);
2. *aim*: in the kick lane (0.065–0.10 m behind the ball, within 0.01 m of the line) turn to θ;
3. *kick*: once the heading error is at most 1.5° (half the action spacing), close to 0.07 m
   behind the ball (its kicker spot then lies 0.01 m from the ball's centre) and call ``kick()``
   when ``can_kick()`` — the simulator's kick does not check it.

After the kick the robot stands still; its later actions have no effect, it still pays −1 per
step until the episode ends, and the traces carry the terminal reward back to the kick decision.
"""

from __future__ import annotations

from math import cos, radians, sqrt

from tbsim import jmath as jm
from tbsim.geometry.units import best_turn_rad

from tbsim.controllers.learning.adapters import ShootingAdapter, shooting_observation
from tbsim.controllers.learning.base import LearningControlSystem
from tbsim.controllers.learning.settings import learner_options

__all__ = ["LearningShooter", "aim_and_kick"]

APPROACH_BEHIND = 0.08
KICK_BEHIND = 0.07
LANE_NEAR, LANE_FAR, LANE_WIDTH = 0.065, 0.10, 0.01
AIM_TOLERANCE = radians(1.5)
TURN_PER_STEP = radians(18.0)  # 2π rad/s over 50 ms
MAX_SPEED = 0.30


class LearningShooter(LearningControlSystem):
    """Shooting past a goalie with Sarsa(λ)/Q(λ) over the paper's 4 variables, 19 kick directions."""

    DEFAULT_ALPHA = 0.1
    declared_options = learner_options(DEFAULT_ALPHA)
    scenario = "shooting"
    referee_hint = "a tbsim.scenarios.ShootingReferee"

    def make_adapter(self) -> ShootingAdapter:
        return ShootingAdapter(self.robot)

    def episode_started(self) -> None:
        self.kicked = False

    def observe(self, advance: bool = True) -> list[float]:
        a = self.adapter
        rb, bg, bk = a.vectors()
        if advance:  # what act() needs this step; advance=False stays pure
            self._ball = rb
            self._bearing = jm.atan2(bg[1], bg[0])
        return shooting_observation(bg, bk, a.sign)

    def raw_observation(self) -> list[float]:
        return self.adapter.raw_state()

    def act(self) -> None:
        r = self.robot
        if self.kicked:
            r.set_speed(-1, 0.0)
            return
        heading = self._bearing + self.adapter.offsets_rad[self.action]
        if aim_and_kick(r, self._ball, heading, self.referee.dt):
            self.referee.report_kick()
            self.kicked = True


def aim_and_kick(r, ball: tuple[float, float], heading: float, dt: float) -> bool:  # type: ignore[no-untyped-def]
    """One step of the aim-and-kick behaviour (module docstring) for the kick ``heading``, with
    ``ball`` the vector robot → ball; True when it kicked (the robot then stands still). Shared
    with the match skills of :mod:`tbsim.controllers.hybrid`, so drill and match kick alike."""
    ux = jm.cos(heading)
    uy = jm.sin(heading)
    bx, by = ball
    along = bx * ux + by * uy  # how far the robot is behind the ball along the kick line
    lateral = -bx * uy + by * ux
    if LANE_NEAR <= along <= LANE_FAR and abs(lateral) <= LANE_WIDTH:
        r.set_steer_heading(-1, heading)
        err = abs(best_turn_rad(r.get_steer_heading(-1), heading))
        if err <= AIM_TOLERANCE:
            if r.can_kick(-1):
                r.kick(-1)
                r.set_speed(-1, 0.0)
                return True
            r.set_speed(-1, min(1.0, max(0.0, along - KICK_BEHIND) / (MAX_SPEED * dt)))
        else:
            r.set_speed(-1, 0.0)
        return False
    px = bx - APPROACH_BEHIND * ux  # robot -> approach point
    py = by - APPROACH_BEHIND * uy
    dist = sqrt(px * px + py * py)
    to_point = jm.atan2(py, px)
    r.set_steer_heading(-1, to_point)
    residual = max(0.0, abs(best_turn_rad(r.get_steer_heading(-1), to_point)) - TURN_PER_STEP)
    r.set_speed(-1, min(1.0, dist / (MAX_SPEED * dt)) * max(0.0, cos(residual)))
    return False

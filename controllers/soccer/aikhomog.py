"""AIKHomoG: a homogeneous potential-field team with a ball handler (stock-teams §7).

All five robots run the same code; the player number is never used. Each step a robot decides
whether it is the team's *ball handler* (no teammate is clearly better placed for the ball):

* a **non-handler** sums a potential field: inverse-square repulsion from teammates and the four
  walls, and attraction (gain 2) to a goalie spot 6 cm in front of our goal line that slides with
  the ball (|y| ≤ 0.25) and to two offensive spots at x = ±1.096, y = ±0.31. A spot that the robot
  or a teammate holds is skipped, and a robot standing on a spot feels no force. Below a force of
  1 it stands and faces the ball; otherwise it moves at half speed along the force, deflected round
  nearby players;
* the **handler** finds a free direction toward their goal past the players in the way, and runs at
  full speed to a kick position just behind the ball. When it can kick, it kicks toward the kick
  position if the ball lies within 15° of the free goal direction, and otherwise steers to the
  *negated* free-goal heading (a quirk of the original, kept).

The side comes from the opponents' goal vector at configure time. Obstacles for the free
direction live in :mod:`tbsim.controllers.soccer.aik_obstacles`. Exactness notes: teammate and opponent
vectors are turned into centre vectors by ``clone`` + ``setr(r + 0.06)`` (never by hand), and the
teammate centres are computed once per step and shared by the handler test, the field and the
free direction (the sensors return equal values on every call within a step, and the original
never changes the world in between). Only the last display text of a step is built.
"""

from __future__ import annotations

import math
from typing import Any

from tbsim import jmath as jm
from tbsim.geometry.units import PI, PI2
from tbsim.geometry.vec2 import Vec2
from tbsim.kernel.control import OK, ControlSystem

from tbsim.controllers.soccer.aik_obstacles import (
    Obstacle,
    angle_a,
    free_direction,
    obstacle_list_text,
)
from tbsim.controllers.soccer.jsemantics import acos, ieee_div, java_int, rad_to_deg_int

FIELD_WIDTH = 1.525
FIELD_LENGTH = 2.74
GOAL_WIDTH = 0.5
MARGIN = 0.02
RANGE = 0.3
RADIUS = 0.06
#: Gain of the goalie spot and of both offensive spots.
GOALIE_G = 2.0
FORCE_LIMIT = 1.0
#: Length of the kick-position offset behind the ball: (1/√2) × 0.06 = 0.04242640687119285.
KICK_OFFSET = (1.0 / math.sqrt(2)) * 0.06

_HALF_PI = PI / 2.0
_HALF_WIDTH = FIELD_WIDTH / 2
_HALF_LENGTH = FIELD_LENGTH / 2


class AIKHomoG(ControlSystem):
    """TeamBots' AIKHomoG: ball handler plus potential-field support, one code for all."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    robot_kind = "SocSmall"

    def configure(self) -> None:
        goal = self.robot.get_opponents_goal(0)
        if goal.x > 0.0:  # West: attacking +x
            self.side = -1
            self.forward_angle = 0.0
            self.goalie_x = (-FIELD_LENGTH) / 2 + RADIUS
            spot_x = (4.0 * FIELD_LENGTH) / 10.0
        else:
            self.side = 1
            self.forward_angle = PI
            self.goalie_x = FIELD_LENGTH / 2 - RADIUS
            spot_x = ((-4.0) * FIELD_LENGTH) / 10.0
        self.offpos1 = Vec2(spot_x, GOAL_WIDTH / 2.0 + RADIUS)
        self.offpos2 = Vec2(spot_x, (-GOAL_WIDTH) / 2.0 - RADIUS)

    # -- helpers -------------------------------------------------------------------------------
    def _is_handler(self, ball: Vec2, mates: list[Vec2]) -> bool:
        """No teammate is behind the ball and near it, nor (for a far ball) clearly nearer to it.

        "Behind" means nearer our own goal: smaller x for West (side −1), larger for East.
        """
        return _is_handler(self.side < 0, ball, mates)

    def _force(self, ts: int, ball: Vec2, mates: list[Vec2]) -> tuple[float, float]:
        """The potential field (x, y) at my position; (0, 0) when I hold a role spot."""
        pos = self.robot.get_position(ts)
        return _force(pos.x, pos.y, self.goalie_x, self.side < 0, self.offpos1, self.offpos2, ball, mates)

    # -- step ----------------------------------------------------------------------------------
    def step(self) -> int:
        return _step(self.robot, self.side < 0, self.goalie_x, self.offpos1, self.offpos2,
                     self.forward_angle)


def _step(robot: Any, west: bool, goalie_x: float, offpos1: Vec2, offpos2: Vec2,
          forward_angle: float) -> int:
    """AIKHomoG.step (a function, so that the compiled build types the robot and its vectors:
    the sensor calls are then C calls; the robot must be a SocSmallSim there)."""
    ts = robot.get_time()
    ball = robot.get_ball(ts)
    mates = robot.get_teammates(ts)
    _to_centres(mates)

    if not _is_handler(west, ball, mates):
        pos = robot.get_position(ts)
        fx, fy = _force(pos.x, pos.y, goalie_x, west, offpos1, offpos2, ball, mates)
        if math.sqrt(fx * fx + fy * fy) < FORCE_LIMIT:
            robot.set_steer_heading(ts, ball.t)
            robot.set_speed(ts, 0.0)
            robot.set_display_string("tracking ball")
        else:
            f = Vec2(fx, fy)
            heading, _ = free_direction(f, 0.3, robot.get_opponents(ts), mates)
            robot.set_steer_heading(ts, heading)
            robot.set_speed(ts, 0.5)
            robot.set_display_string(
                f"force: {java_int(100.0 * f.r)}, {rad_to_deg_int(f.t)}"
            )
        return OK

    opponents = robot.get_opponents(ts)
    oppgoal = robot.get_opponents_goal(ts)
    fgd = oppgoal.clone()
    heading, obstacles = free_direction(oppgoal, oppgoal.r, opponents, mates)
    shown_t = oppgoal.t
    fgd.sett(heading)
    aim = oppgoal if angle_a(fgd.t, forward_angle) > PI / 6.0 else fgd
    if not robot.can_kick(ts):
        target = kick_position(ball, aim)
        heading, obstacles = free_direction(target, 0.3, opponents, mates)
        shown_t = target.t
        robot.set_steer_heading(ts, heading)
        robot.set_speed(ts, 1.0)
    else:
        if angle_a(fgd.t, ball.t) > PI / 12:
            robot.set_steer_heading(ts, -fgd.t)
        else:
            robot.set_steer_heading(ts, kick_position(ball, fgd).t)
            robot.kick(ts)
        robot.set_speed(ts, 1.0)
    robot.set_display_string(_free_direction_text(shown_t, obstacles, heading))
    return OK


def _to_centres(mates: list[Vec2]) -> None:
    """Fresh surface vectors made centre vectors in place: m.setr(m.r + 0.06)."""
    sin = jm.sin
    cos = jm.cos
    for m in mates:
        r = m.r = m.r + RADIUS
        t = m.t
        m.y = r * sin(t)
        m.x = r * cos(t)


def _is_handler(west: bool, ball: Vec2, mates: list[Vec2]) -> bool:
    """AIKHomoG._is_handler (a function, so that the compiled build types it).

    No teammate is behind the ball and near it, nor (for a far ball) clearly nearer to it.

    "Behind" means nearer our own goal: smaller x for West (side −1), larger for East.
    """
    bx = ball.x
    by = ball.y
    br = ball.r
    ball_back = bx < 0.0 if west else 0.0 < bx  # the ball is in our half
    for m in mates:
        mx = m.x
        dx = bx - mx
        dy = by - m.y
        dr = math.sqrt(dx * dx + dy * dy)
        if (mx < bx if west else bx < mx) and ball_back and dr < RANGE:
            return False
        if br >= RANGE and dr + MARGIN < br:
            return False
    return True


def _force(px: float, py: float, goalie_x: float, west: bool, offpos1: Vec2, offpos2: Vec2,
       ball: Vec2, mates: list[Vec2]) -> tuple[float, float]:
    """AIKHomoG._force at my position (px, py): the potential field (x, y); (0, 0) when I hold a role spot.

    The original builds every term as a Vec2 (clone/sub/setr/add); here the same float
    operations are written out and only the atan2 results that a later operation reads are
    computed.
    """
    sin = jm.sin
    cos = jm.cos
    atan2 = jm.atan2
    fx = 0.0
    fy = 0.0
    for m in mates:  # repulsion: clone, rotate by π, setr(1 / r²), add
        t = m.t + PI
        while t > PI2:
            t -= PI2
        while t < 0.0:
            t += PI2
        k = 1.0 / (m.r * m.r)
        fx = fx + k * cos(t)
        fy = fy + k * sin(t)
    r1 = _HALF_WIDTH - py
    r2 = _HALF_WIDTH + py
    fx = fx + 0.0
    fy = fy + (1.0 / (r2 * r2) - 1.0 / (r1 * r1))
    r1 = _HALF_LENGTH - px
    r2 = _HALF_LENGTH + px
    fx = fx + (1.0 / (r2 * r2) - 1.0 / (r1 * r1))
    fy = fy + 0.0

    # gp := Vec2(goalie_x, 0) − pos; gpb := clone(ball) − gp
    bx = ball.x - (goalie_x - px)
    by = ball.y - (0.0 - py)
    if (bx < 0.0) if west else (0.0 < bx):  # gpb.x lies nearer our own goal than 0
        k = -1.0 if by < 0.0 else 1.0
    else:
        k = sin(atan2(by, bx) if math.sqrt(bx * bx + by * by) > 0.0 else ball.t)
    # the goalie spot, |y| ≤ 0.25: gp := Vec2(goalie_x, (k × 0.5) / 2) − pos
    gx = goalie_x - px
    gy = (k * 0.5) / 2 - py
    gr = math.sqrt(gx * gx + gy * gy)
    if gr < MARGIN:
        return 0.0, 0.0
    for m in mates:  # _held(mates, gx, gy), written out
        dx = m.x - gx
        dy = m.y - gy
        if math.sqrt(dx * dx + dy * dy) < MARGIN:
            break
    else:
        t = atan2(gy, gx)
        k = GOALIE_G / (gr * gr)
        fx = fx + k * cos(t)
        fy = fy + k * sin(t)

    for spot in (offpos1, offpos2):
        rx = spot.x - px
        ry = spot.y - py
        rr = math.sqrt(rx * rx + ry * ry)
        if rr < MARGIN:
            return 0.0, 0.0
        for m in mates:  # _held(mates, rx, ry), written out
            dx = m.x - rx
            dy = m.y - ry
            if math.sqrt(dx * dx + dy * dy) < MARGIN:
                held = True
                break
        else:
            held = False
        if held:
            fx = fx + 0.0
            fy = fy + 0.0
        else:
            t = atan2(ry, rx)
            k = GOALIE_G / (rr * rr)
            fx = fx + k * cos(t)
            fy = fy + k * sin(t)
    return fx, fy


def kick_position(ball: Vec2, target: Vec2) -> Vec2:
    """Where to stand to kick the ball toward ``target``: 4.24 cm behind the ball (egocentric).

    When that point lies beyond the ball as seen from me (less than 90° between me→ball and the
    offset), the offset is turned until perpendicular to me→ball, so the robot goes round the ball.
    """
    v = target.clone()
    v.sub(ball)
    alpha = v.t + PI
    v = Vec2(KICK_OFFSET * jm.cos(alpha), KICK_OFFSET * jm.sin(alpha))
    bx = ball.x
    by = ball.y
    alpha = acos(ieee_div(bx * v.x + by * v.y, ball.r * v.r))
    if alpha < _HALF_PI:
        if bx * v.y - by * v.x > 0.0:
            v.sett(v.t + (_HALF_PI - alpha))
        else:
            v.sett(v.t - (_HALF_PI - alpha))
    v.add(ball)
    return v


def _free_direction_text(goal_t: float, obstacles: list[Obstacle], heading: float) -> str:
    return (
        f"{rad_to_deg_int(goal_t)} {obstacle_list_text(obstacles)} -> {rad_to_deg_int(heading)}"
    )

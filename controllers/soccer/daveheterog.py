"""DaveHeteroG: a fixed offender and goalie, and man-to-man marking for the rest.

Player 3 is the offender: it runs to a spot 0.054 m behind the ball on the line from their goal
(sidestepping by a robot radius when that spot is on the wrong side of the ball), turns to a
kick heading when within 0.01 m of it, and kicks when it can. Player 0 keeps goal, one radius
in front of our goal line, level with the ball (clamped to ±0.27 m). The others assume that the
teammate nearest the ball is the offender and the one nearest our goal the goalie, then hand
out opponents in order of their distance to the ball: a player marks the first opponent it is
nearer to than every free teammate, aiming 0.114 m from it on the ball side, pushed away from
nearby robots. A player that gets no opponent "wanders": it steers to ``Math.random() × 2 ×
3.141``. That happens every step 0 (the kin sensors are still empty) and whenever the hand-out
runs out of teammates, so Java's games differ from run to run.

**Randomness:** ``Math.random()`` is replaced by the robot's own stream from the run's seed
(:func:`tbsim.randomness.math_random`, key ``("DaveHeteroG", robot id, "wander heading")``). Its
games are therefore reproducible in tbsim but compared with Java by distribution only.

Quirks kept: the "taken" flags are sized by the number of opponents but indexed by teammates
(more teammates than opponents fails, as in Java); the teammate nearest the goal counts as taken
even when it is also nearest the ball (counted twice); the opponent hand-out stops when the
count reaches the team size. Only the fields the original reads are computed (an ``r`` from x and
y is the same double as Vec2's).
"""

from __future__ import annotations

import logging
from math import sqrt

from tbsim.geometry.vec2 import Vec2
from tbsim.kernel.control import OK, ControlSystem
from tbsim.randomness import math_random

from tbsim.controllers.soccer.jsemantics import ieee_div, java_max, java_min

log = logging.getLogger(__name__)

#: The original's rounded π in its kick angle and wander heading.
PI_ROUGH = 3.141
GOALIE_Y_LIMIT = 0.27


class DaveHeteroG(ControlSystem):
    """TeamBots' DaveHeteroG (no state between steps but the wander stream)."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    robot_kind = "SocSmall"

    def configure(self) -> None:
        robot = self.robot
        robot.set_base_speed(robot.MAX_TRANSLATION)
        self.random = math_random(self.context, "DaveHeteroG", robot.get_id(), "wander heading")

    def step(self) -> int:
        robot = self.robot
        ct = robot.get_time()
        me = robot.get_position(ct)
        mx = me.x
        my = me.y
        ball = robot.get_ball(ct)
        bx = ball.x + mx
        by = ball.y + my
        goal = robot.get_our_goal(ct)
        gx = goal.x + mx
        gy = goal.y + my
        goal_dir = 1.0 if robot.get_opponents_goal(ct).x > 0 else -1.0
        mates = robot.get_teammates(ct)
        mates_abs = [(m.x + mx, m.y + my) for m in mates]
        opps = robot.get_opponents(ct)
        opps_abs = [(o.x + mx, o.y + my) for o in opps]

        dx = bx - mx
        dy = by - my
        min_r = sqrt(dx * dx + dy * dy)
        nearest_ball = -1
        for i, (ax, ay) in enumerate(mates_abs):
            dx = bx - ax
            dy = by - ay
            r = sqrt(dx * dx + dy * dy)
            if r < min_r:
                min_r = r
                nearest_ball = i

        player = robot.get_player_number(-1)
        if player == 3:
            self._offend(ct, mx, my, bx, by, gx, goal_dir)
            return OK

        taken = [False] * len(opps_abs)
        for i in range(len(mates_abs)):
            taken[i] = False
        n_taken = 0
        if nearest_ball != -1:
            taken[nearest_ball] = True
            n_taken += 1

        min_r = robot.get_our_goal(ct).r
        nearest_goal = -1
        for i, (ax, ay) in enumerate(mates_abs):
            dx = gx - ax
            dy = gy - ay
            r = sqrt(dx * dx + dy * dy)
            if r < min_r:
                min_r = r
                nearest_goal = i

        if player == 0:
            target = Vec2(0.0, 0.0)
            target.setx(gx + robot.RADIUS if gx < 0 else gx - robot.RADIUS)
            target.sety(java_min(java_max(by, -GOALIE_Y_LIMIT), GOALIE_Y_LIMIT))
            target.sub(me)
            robot.set_steer_heading(ct, target.t)
            robot.set_speed(ct, 1.0)
            return OK
        if nearest_goal != -1:
            taken[nearest_goal] = True
            n_taken += 1

        handled = [False] * len(opps_abs)
        n_handled = 0
        while n_handled < len(opps_abs) and n_taken < len(mates_abs) + 1:
            to_ball = Vec2(100000.0, 0.0)
            victim = -1
            for i, (ox, oy) in enumerate(opps_abs):
                if not handled[i]:
                    v = Vec2(bx - ox, by - oy)
                    if v.r < to_ball.r:
                        to_ball = v
                        victim = i
            if victim == -1:
                log.error("ERROR! with %d opponents handled, none are closest to the ball.", n_handled)
                raise IndexError("DaveHeteroG: no opponent is closest to the ball (Java: index -1)")
            handled[victim] = True
            n_handled += 1

            ox, oy = opps_abs[victim]
            dx = ox - mx
            dy = oy - my
            min_r = sqrt(dx * dx + dy * dy)
            marker = -1
            for i, (ax, ay) in enumerate(mates_abs):
                if not taken[i]:
                    dx = ox - ax
                    dy = oy - ay
                    r = sqrt(dx * dx + dy * dy)
                    if r < min_r:
                        min_r = r
                        marker = i
            if marker == -1:
                robot.set_steer_heading(ct, self._block_heading(ox - mx, oy - my, to_ball, mates, opps))
                robot.set_speed(ct, 1.0)
                return OK
            taken[marker] = True
            n_taken += 1

        # nobody to mark: wander
        robot.set_steer_heading(ct, self.random.next_double() * 2 * PI_ROUGH)
        robot.set_speed(ct, 1.0)
        return OK

    def _offend(self, ct: int, mx: float, my: float, bx: float, by: float, gx: float, goal_dir: float) -> None:
        """Player 3: get behind the ball facing their goal, turn to the kick angle, kick."""
        robot = self.robot
        radius = robot.RADIUS
        theirs = robot.get_opponents_goal(ct)
        dest = Vec2((theirs.x + mx) - bx, (theirs.y + my) - by)
        kick_angle = dest.t + PI_ROUGH / 4
        dest.setr(-radius * 0.9)
        dest.x = dest.x + bx  # dest.add(ball): only x and y are read before the next rebuild
        dest.y = dest.y + by
        dest = Vec2(dest.x - mx, dest.y - my)
        if dest.x * goal_dir < 0:
            dest.sety(dest.y + radius if dest.y < 0 else dest.y - radius)
        if dest.r < robot.KICKER_SPOT_RADIUS / 2:
            if robot.can_kick(ct):
                robot.kick(ct)
            else:
                robot.set_steer_heading(ct, kick_angle)
                robot.set_speed(ct, 0.0)
            return
        robot.set_steer_heading(ct, dest.t)
        if dest.r < radius and (mx - gx) * goal_dir < radius * 2:
            robot.set_speed(ct, dest.r / radius)
        else:
            robot.set_speed(ct, 1.0)

    def _block_heading(self, px: float, py: float, to_ball: Vec2, mates: list, opps: list) -> float:
        """Heading to the marking spot: the opponent, plus 1.9 radii toward the ball, plus a
        push away from every robot (teammates three times as strongly), scaled by 2 radii."""
        radius = self.robot.RADIUS
        spot = Vec2(px, py)
        to_ball.setr(radius * 1.9)
        spot.add(to_ball)
        push = Vec2(0.0, 0.0)
        for m in mates:
            force = m.clone()
            force.setr(ieee_div(-radius * 3, force.r))
            push.add(force)
        for o in opps:
            force = o.clone()
            force.setr(ieee_div(-radius, force.r))
            push.add(force)
        push.setr(push.r * radius * 2)
        spot.add(push)
        return spot.t

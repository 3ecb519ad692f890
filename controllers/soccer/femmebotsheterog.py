"""FemmeBotsHeteroG: M. Bernardine Dias's team of a keeper, a defender, a centre and two wings.

Each step a robot sizes up the field (who of the two teams is nearest the ball, and whether that
is itself; where the ball stands between the goals) and plays its number's part:

* 0, keeper: chases the ball while it is in our half, else returns to the goal mouth, and on the
  goal line shuffles north or south with the ball;
* 1, defender: holds a point three radii in front of our goal while the ball is nearer their goal
  than twice its distance from ours, else blocks halfway between ball and goal;
* 3, centre: if nearest the ball it attacks (aiming alternately a radius either side of the goal
  centre when close), chases a ball no teammate is nearer to, else waits at the centre spot;
* 2 and 4, wings: attack when nearest or when the ball is in their half, else wait three radii
  north / south and three radii toward their goal of the centre spot.

Waiting players step straight away from a robot within 1.5 radii. Nobody kicks toward its own
goal; facing that way with the ball in the kicker, a robot turns round instead. Deterministic (no
randomness).

The heading command is a vector kept from step to step. As in the original it sometimes *is* the
vector just computed (a goal or ball sensor reading, a target) and is turned or reset in place, and
a player that decides to stand still keeps last step's vector, already turned; this aliasing is
part of the behaviour and is kept.
"""

from __future__ import annotations

from math import sqrt

from tbsim.geometry.vec2 import PI, Vec2
from tbsim.kernel.control import OK, ControlSystem

RADIUS = 0.06


def closest_to(ref: Vec2, contenders: list[Vec2]) -> Vec2:
    """The contender nearest ``ref``, rebuilt from its length and heading (first on ties).

    Each contender is remade as a vector of length r at heading t (normalised to [0, 2π], so
    its x, y may differ in the last bit from the original's); the result is that remade vector,
    or the zero vector when there are none.
    """
    best = Vec2(0, 0)
    best_distance = 99999.0
    rx = ref.x
    ry = ref.y
    for c in contenders:
        v = Vec2.raw(0.0, 0.0, 0.0, c.r)
        v.sett(c.t)
        dx = v.x - rx
        dy = v.y - ry
        d = sqrt(dx * dx + dy * dy)
        if d < best_distance:
            best = v
            best_distance = d
    return best


def _from_minus(a: Vec2, b: Vec2) -> Vec2:
    """``Vec2(a.x, a.y)`` minus ``b``."""
    v = Vec2(a.x, a.y)
    v.sub(b)
    return v


class FemmeBotsHeteroG(ControlSystem):
    """TeamBots' FemmeBotsHeteroG: five roles by player number, one persistent heading vector."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    robot_kind = "SocSmall"

    def configure(self) -> None:
        self.just_do_it = Vec2(0, 0)

    # -- situation ---------------------------------------------------------------------------
    def _assess(self) -> None:
        robot = self.robot
        ts = self.ts = robot.get_time()
        self.my_id = robot.get_player_number(ts)
        position = robot.get_position(ts)
        self.centre = Vec2(-position.x, -position.y)
        ball = self.ball = robot.get_ball(ts)
        their_goal = self.their_goal = robot.get_opponents_goal(ts)
        our_goal = self.our_goal = robot.get_our_goal(ts)
        mates = robot.get_teammates(ts)
        opponents = robot.get_opponents(ts)

        mate_near_ball = closest_to(ball, mates)
        opp_near_ball = closest_to(ball, opponents)
        self.change = 0
        self.speed = 1.0
        self.ball_to_team = _from_minus(mate_near_ball, ball)
        ball_to_opp = _from_minus(opp_near_ball, ball)
        if self.ball_to_team.r > ball_to_opp.r:
            nearest = ball_to_opp.r
        else:
            nearest = self.ball_to_team.r
        self.i_am_closest = nearest >= ball.r

        self.ball_to_goal = _from_minus(their_goal, ball)
        self.ball_to_home = _from_minus(our_goal, ball)
        me = Vec2(0, 0)
        self.nearest_mate = closest_to(me, mates)
        self.nearest_opp = closest_to(me, opponents)
        self.kick_it = ball.x * their_goal.x >= 0

    # -- shared moves ------------------------------------------------------------------------
    def _aim_off_goal(self) -> Vec2:
        """Their goal, ``change`` radii to the side; ``change`` then goes 0 → 1 → −1 → 1."""
        g = self.their_goal
        aim = Vec2(g.x, g.y + (RADIUS * self.change))
        self.change = 1 if self.change == 0 else self.change * (-1)
        return aim

    def _kick_position(self) -> Vec2:
        ball = self.ball
        spot = Vec2(ball.x, ball.y)
        spot.sub(self._aim_off_goal())
        spot.setr(RADIUS)
        spot.add(ball)
        return spot

    def _block_position(self) -> Vec2:
        ball = self.ball
        spot = Vec2(ball.x, ball.y)
        spot.add(self.our_goal)
        spot.setr(spot.r * 0.5)
        return spot

    def _attack(self) -> None:
        """What the centre and the wings do when nearest the ball."""
        if self.our_goal.r < RADIUS:
            self.change = 0
            g = self.their_goal
            self.just_do_it = Vec2(g.x, g.y + (RADIUS * self.change))
        elif self.their_goal.r < RADIUS * 5:
            self.just_do_it = self._aim_off_goal()
        else:
            self.just_do_it = self._kick_position()

    def _go_or_stop(self, target: Vec2) -> None:
        """Stand still within two radii of ``target`` (keeping the old heading), else go there."""
        if target.r < RADIUS * 2:
            self.speed = 0.0
        else:
            self.just_do_it = target
            self._avoid_collision()

    def _avoid_collision(self) -> None:
        for near in (self.nearest_mate, self.nearest_opp):
            if near.r < RADIUS * 1.5:
                v = self.just_do_it
                v.setx(-near.x)
                v.sety(-near.y)
                v.setr(1.0)
                return

    # -- roles ---------------------------------------------------------------------------------
    def _defender(self) -> None:
        if self.ball_to_goal.r < (2 * self.ball_to_home.r):
            post = Vec2(0, 0)
            post.setx(self.our_goal.x + RADIUS * 3)
            post.sety(self.our_goal.y + RADIUS * 2)
            self._go_or_stop(post)
        else:
            self.just_do_it = self._block_position()
            if self.ball.r <= RADIUS:
                self.just_do_it = self.their_goal

    def _keeper(self) -> None:
        ball = self.ball
        our_goal = self.our_goal
        v = self.just_do_it
        if ball.x * our_goal.x > 0:
            v.sett(ball.t)
            self.kick_it = True
        elif abs(our_goal.x) > RADIUS * 1.4 or abs(our_goal.y) > RADIUS * 4.25:
            v.sett(our_goal.t)
            self.speed = 1.0
            self._avoid_collision()
        else:
            v.sety(7 if ball.y > 0 else -7)
            v.setx(1 if our_goal.x > 0 else -1)
            self.speed = 0.0 if abs(ball.y) < RADIUS * 0.1 else 1.0

    def _centre_forward(self) -> None:
        if self.i_am_closest:
            self._attack()
        elif self.ball_to_team.r > self.ball.r:
            self.just_do_it = self.ball
        else:
            self._go_or_stop(self.centre)

    def _wing(self) -> None:
        if self.i_am_closest:
            self._attack()
        elif self.ball_to_goal.r <= self.ball_to_home.r:
            self.just_do_it = self._kick_position()
        else:
            post = Vec2(0, 0)
            centre = self.centre
            if self.my_id == 2:
                post.setx(centre.x + RADIUS * 3)
                post.sety(centre.y + RADIUS * 3)
            elif self.my_id == 4:
                post.setx(centre.x + RADIUS * 3)
                post.sety(centre.y - RADIUS * 3)
            self._go_or_stop(post)

    def step(self) -> int:
        self._assess()
        my_id = self.my_id
        if my_id == 3:
            self._centre_forward()
        elif my_id in (2, 4):
            self._wing()
        elif my_id == 0:
            self._keeper()
        elif my_id == 1:
            self._defender()

        robot = self.robot
        ts = self.ts
        if not self.kick_it and robot.can_kick(ts):
            self.just_do_it.sett(self.ball.t + PI)
        robot.set_steer_heading(ts, self.just_do_it.t)
        robot.set_speed(ts, self.speed)
        if self.kick_it and robot.can_kick(ts):
            robot.kick(ts)
        return OK

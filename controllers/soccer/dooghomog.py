"""DoogHomoG: every robot picks its role each step — attacker, goalie or "goon".

* **Attack** if no teammate is nearer the ball: head for a point one robot radius behind the ball
  on the line from a spot 0.18 m inside their goal post on my side of the field, and (from then
  on, in every mode, until the next attack step decides otherwise) kick whenever the ball is in
  the kicker while their goal centre is within 1 m.
* **Goalie** if no teammate is nearer our goal: run back while farther out than 90 % of the goal
  line's |x|, else shuttle up or down toward the ball's height inside the goal mouth.
* **Goon** otherwise: run at the nearest opponent that no teammate is within 0.15 m of.

A robot whose position has not changed by a single bit for more than 50 steps (100 in
DoogHeteroG) steers to ``Math.random() × 2π`` until its counter passes twice that and restarts.
Speed is always full.

**Randomness:** ``Math.random()`` is replaced by the robot's own stream from the run's seed
(:func:`tbsim.randomness.math_random`, key ``(team name, robot id, "stuck heading")``). Java's
games are reproducible until a robot stays put long enough to draw; they are compared with Java
by distribution (see tests/teams/test_teams3_*.py).

Quirks kept: the "closest to" test compares my centre with teammates' *surface* points and a tie
loses; the goal spot of the attack is moved by writing ``y`` alone (its heading is stale, only x
and y are read); the goalie's "stay" command is a zero vector that keeps the heading of the
vector it was built from.
"""

from __future__ import annotations

from math import sqrt

from tbsim.geometry.vec2 import Vec2
from tbsim.kernel.control import OK, ControlSystem
from tbsim.randomness import math_random

PI = 3.141592653589793
DEFENDED_DISTANCE = 0.03
ROBOT_RADIUS = 0.06
GOAL_WIDTH = 0.4
KICK_DISTANCE = 1.0
#: a teammate this near an opponent (centre to surface) "defends" it
_DEFENDED = 2 * ROBOT_RADIUS + DEFENDED_DISTANCE
#: the attack aims this far inside their post on my side of the field
_AIM_OFFSET = 0.9 * (GOAL_WIDTH / 2.0)
_POST = GOAL_WIDTH / 2.0


class DoogHomoG(ControlSystem):
    """TeamBots' DoogHomoG. State between steps: my and the ball's last position, the stuck
    counter and the kick flag."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    robot_kind = "SocSmall"
    team_name = "DoogHomoG"
    #: steps without moving before the random escape heading
    stuck_limit = 50.0

    def configure(self) -> None:
        self.prev_x = 0.0
        self.prev_y = 0.0
        self.prev_ball_x = 0.0
        self.prev_ball_y = 0.0
        self.kick_it = False
        self.stuck_count = 0
        self.random = math_random(self.context, self.team_name, self.robot.get_id(), "stuck heading")

    def _closest_to(self, px: float, py: float, sx: float, sy: float) -> bool:
        """No teammate's surface point (seen from me, shifted by p) is as near the spot as p is."""
        dx = px - sx
        dy = py - sy
        mine = sqrt(dx * dx + dy * dy)
        for m in self.mates:
            dx = (m.x + px) - sx
            dy = (m.y + py) - sy
            if sqrt(dx * dx + dy * dy) <= mine:
                return False
        return True

    def choose_heading(self) -> float:
        """This step's role and its steering heading (the original's Cmd.t)."""
        if self._closest_to(self.mx, self.my, self.bx, self.by):
            return self._attack()
        og = self.our_goal
        if self._closest_to(self.mx, self.my, og.x + self.mx, og.y + self.my):
            return self._goalie()
        return self._goon()

    def step(self) -> int:
        robot = self.robot
        ct = robot.get_time()
        me = robot.get_position(ct)
        mx = self.mx = me.x
        my = self.my = me.y
        ego = self.ego_ball = robot.get_ball(ct)
        self.bx = ego.x + mx
        self.by = ego.y + my
        self.our_goal = robot.get_our_goal(ct)
        self.their_goal = robot.get_opponents_goal(ct)
        self.mates = robot.get_teammates(ct)
        self.opps = robot.get_opponents(ct)

        heading = self.choose_heading()

        if abs(mx - self.prev_x) == 0.0 and abs(my - self.prev_y) == 0.0:
            self.stuck_count += 1
        else:
            self.stuck_count = 0
        if self.stuck_count > self.stuck_limit:
            robot.set_steer_heading(ct, self.random.next_double() * 2 * PI)
            if self.stuck_count > 2 * self.stuck_limit:
                self.stuck_count = 0
        else:
            robot.set_steer_heading(ct, heading)
        robot.set_speed(ct, 1.0)
        self.prev_x = mx
        self.prev_y = my
        self.prev_ball_x = self.bx
        self.prev_ball_y = self.by
        if robot.can_kick(ct) and self.kick_it:
            robot.kick(ct)
        return OK

    # -- roles -------------------------------------------------------------------------------
    def _attack(self) -> float:
        ego = self.ego_ball
        theirs = self.their_goal
        spot = Vec2(ego.x, ego.y)
        aim_y = theirs.y
        if self.my > 0:
            aim_y += _AIM_OFFSET
        if self.my < 0:
            aim_y -= _AIM_OFFSET
        spot.sub(Vec2.raw(theirs.x, aim_y, theirs.t, theirs.r))  # only the aim's x and y are read
        spot.setr(ROBOT_RADIUS)
        spot.add(ego)
        self.kick_it = abs(theirs.r) < KICK_DISTANCE
        return spot.t

    def _goon(self) -> float:
        victim_r = 99999.0
        heading = 0.0  # Vec2(99999, 0).t
        for o in self.opps:
            if self._undefended(o) and o.r < victim_r:
                victim_r = o.r
                heading = o.t
        return heading

    def _undefended(self, opp: Vec2) -> bool:
        mx = self.mx
        my = self.my
        ax = opp.x + mx
        ay = opp.y + my
        for m in self.mates:
            dx = ax - (m.x + mx)
            dy = ay - (m.y + my)
            if sqrt(dx * dx + dy * dy) < _DEFENDED:
                return False
        return True

    def _goalie(self) -> float:
        og = self.our_goal
        if abs(self.mx) < abs((og.x + self.mx) * 0.9):
            return og.t
        cmd = Vec2(og.x, og.y)
        cmd.setx(0.0)
        my = self.my
        by = self.by
        up = my < by
        down = my > by
        if my > _POST:
            up = False
        if my < -_POST:
            down = False
        if down and up:
            cmd.sety(0.0)
        elif down:
            cmd.sety(-1.0)
        elif up:
            cmd.sety(1.0)
        else:
            cmd.sety(0.0)
        return cmd.t

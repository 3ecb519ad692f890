"""BrianTeam: Brian McNamara's homogeneous hand-coded team (TeamBots 2.0e ``BrianTeam``).

Every robot, every step, at full speed:

* **it has the ball** (its centre within 0.12 of the ball and the ball "towards their goal"):
  dribble at the ball, kicking when it has a clear shot (the ball's direction between their posts'
  directions) from near enough, or when it stands in its own goal box (beyond x = ±1.0);
* **otherwise**, if it is the teammate nearest the ball (a 5 cm fudge in its favour): run to a
  point 8 cm behind the ball, swerving by ±π/3 round it when very near but not behind it;
* else, if it is the one nearest our goal while standing in the *opponents'* half: run to the
  centre spot;
* else: back away from an opponent within 12 cm or a teammate within 24 cm, or run at the ball.

Quirks kept (each can change games): "absolute" ball and goals are egocentric vectors plus the
robot's position (not the true points); the shooting range is measured from the robot to the
egocentric goal vector *as if it were a point*; the goal posts are 0.21 from centre (GOAL_WIDTH
0.42); the nearest-opponent vector is turned round *in the robot's cached opponent list*.

Java's ``static`` fields (who was last reported nearest the ball / our goal) are kept in the run
context's ``shared_state("BrianTeam")``, shared by BrianTeam and BriSpec robots as Java's class
statics are; Java only writes them in debugging code switched off at compile time, so they never
change a game. The debug messages go to logging.

Deterministic: no random numbers, no clock. tbsim replays Java's games goal for goal in exact
mode (``tests/teams/test_teams1_reference_games.py``).
"""

from __future__ import annotations

import logging
from math import sqrt

from tbsim.geometry.units import PI, PI2
from tbsim.geometry.vec2 import Vec2
from tbsim.kernel.control import OK, ControlSystem

from tbsim.controllers.soccer.jsemantics import java_max, java_min

log = logging.getLogger("tbsim.controllers.soccer.brianteam")

GOAL_WIDTH = 0.42
BALL_RADIUS = 0.01
ROBOT_RADIUS = 0.06
GOAL_X = 1.0
#: How near "close to the ball" is, beyond touching: the sum (0.06 + 0.01) + 0.05.
CLOSENESS = 0.05
#: A teammate nearer to a place than me by more than this makes me "not the closest".
CLOSEST_FUDGE = 0.05
#: How far behind the ball (0.06 + 0.02) the ball-runner aims.
BEHIND_FUDGE = 0.02

#: Debug switches (compile-time false in the original; they only log).
DEBUG_CLOSEST_TO_OUR_GOAL = False
DEBUG_CLOSEST_TO_BALL = False

_POST = GOAL_WIDTH / 2
_CLOSE = ROBOT_RADIUS + BALL_RADIUS + CLOSENESS
_BEHIND = ROBOT_RADIUS + BEHIND_FUDGE
_THIRD_PI = PI / 3


def normalize_pi(t: float) -> float:
    """Into [0, 2π] by repeated ±2π (strict upper test)."""
    while t > PI2:
        t -= PI2
    while t < 0:
        t += PI2
    return t


def normalize_zero(t: float) -> float:
    """Into [−π, π] by repeated ±2π."""
    while t > PI:
        t -= PI2
    while t < -PI:
        t += PI2
    return t


def between(a: float, b: float, c: float) -> bool:
    """a lies in [min(b, c), max(b, c)], with Java's NaN-propagating max/min."""
    return a <= java_max(b, c) and a >= java_min(b, c)


def toward(a: Vec2, b: Vec2) -> Vec2:
    """The vector from a to b: ``Vec2(b.x, b.y)`` minus a (keeps b's heading if they coincide)."""
    v = Vec2(b.x, b.y)
    v.sub(a)
    return v


def sett_heading(t: float) -> float:
    """The heading ``Vec2.sett(t)`` leaves (its [0, 2π] loops), without the unused x and y."""
    while t > PI2:
        t -= PI2
    while t < 0.0:
        t += PI2
    return t


def _shared_init() -> dict:
    return {"who_closest_to_ball": 0, "who_closest_to_ourgoal": 0}


class BrianTeam(ControlSystem):
    """TeamBots' BrianTeam: no state between steps but the (unused) debug statics."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    robot_kind = "SocSmall"

    def configure(self) -> None:
        self.statics = self.context.shared_state("BrianTeam", _shared_init)

    # -- sensing -------------------------------------------------------------------------------
    def set_instance_vars(self) -> None:
        """Read every sensor the original reads, in its order, into the step's fields."""
        robot = self.robot
        ts = self.curr_time = robot.get_time()
        self.ego_teammates = robot.get_teammates(ts)
        self.ego_opponents = robot.get_opponents(ts)
        me = self.me = robot.get_position(ts)
        eb = self.ego_ball = robot.get_ball(ts)
        ball = self.ball = Vec2(eb.x, eb.y)
        ball.add(me)
        eo = self.ego_ourgoal = robot.get_our_goal(ts)
        ourgoal = self.ourgoal = Vec2(eo.x, eo.y)
        ourgoal.add(me)
        et = self.ego_theirgoal = robot.get_opponents_goal(ts)
        theirgoal = self.theirgoal = Vec2(et.x, et.y)
        theirgoal.add(me)

    def my_id(self) -> int:
        return self.robot.get_id()

    # -- predicates ----------------------------------------------------------------------------
    def i_am_on_west_team(self) -> bool:
        return self.ourgoal.x < 0

    def i_am_on_east_team(self) -> bool:
        return not self.i_am_on_west_team()

    def i_am_closest_to(self, something: Vec2) -> bool:
        """No teammate is nearer to ``something`` than me by over 5 cm.

        The original asks the sensors again for the teammates and, per teammate, for my
        position; within a step they return the same values as ``ego_teammates`` (still
        unmodified when this is called) and ``me``, so those are used.
        """
        me = self.me
        sx = something.x
        sy = something.y
        x = me.x - sx
        y = me.y - sy
        mine = sqrt(x * x + y * y)
        for m in self.ego_teammates:
            x = (m.x + me.x) - sx
            y = (m.y + me.y) - sy
            if sqrt(x * x + y * y) < mine - CLOSEST_FUDGE:
                return False
        return True

    def robot_close_to_ball(self, robot: Vec2) -> bool:
        x = robot.x - self.ball.x
        y = robot.y - self.ball.y
        return not (sqrt(x * x + y * y) > _CLOSE)

    def top_goalpost(self) -> Vec2:
        return Vec2(self.theirgoal.x, self.theirgoal.y + _POST)

    def bottom_goalpost(self) -> Vec2:
        return Vec2(self.theirgoal.x, self.theirgoal.y - _POST)

    def i_am_behind_ball(self) -> bool:
        """The ball is on their side of me in x and its direction lies between the posts'."""
        me = self.me
        if self.i_am_on_east_team():
            if self.ball.x >= me.x:
                return False
        elif self.ball.x <= me.x:
            return False
        top = self.top_goalpost()
        bottom = self.bottom_goalpost()
        top.sub(me)
        bottom.sub(me)
        bt = self.ego_ball.t
        return between(0, normalize_zero(top.t - bt), normalize_zero(bottom.t - bt))

    def i_have_the_ball(self) -> bool:
        return self.robot_close_to_ball(self.me) and self.i_am_behind_ball()

    def i_have_a_clear_shot(self) -> bool:
        if not self.i_have_the_ball():
            return False
        me = self.me
        norm = normalize_pi if self.i_am_on_east_team() else normalize_zero
        d_ball = norm(toward(me, self.ball).t)
        d_top = norm(toward(me, self.top_goalpost()).t)
        d_bottom = norm(toward(me, self.bottom_goalpost()).t)
        return between(d_ball, d_top, d_bottom)

    def i_am_in_my_goalbox(self) -> bool:
        if self.i_am_on_east_team():
            return self.me.x > GOAL_X
        return self.me.x < -GOAL_X

    def i_am_in_top_half_of_field(self) -> bool:
        return self.me.y > 0.1

    # -- headings ------------------------------------------------------------------------------
    def toward_behind_ball(self) -> float:
        """Heading to the point 8 cm behind the ball (their side's opposite), or ±π/3 round it."""
        ball = self.ball
        if self.i_am_on_east_team():
            result = Vec2(ball.x + _BEHIND, ball.y)
        else:
            result = Vec2(ball.x - _BEHIND, ball.y)
        result.sub(self.me)
        if self.robot_close_to_ball(self.me) and not self.i_have_the_ball():
            if self.i_am_in_top_half_of_field() != self.i_am_on_east_team():
                return result.t + _THIRD_PI
            return result.t - _THIRD_PI
        return result.t

    def defend_goal(self) -> float:
        """Heading to a spot 6 cm out from our goal line toward the ball, its y kept to the posts.

        As in the original, the goal vector modified is this step's ``ourgoal`` itself, and the
        post heights are those of *their* goal.
        """
        ball = self.ball
        goal = self.ourgoal
        if ball.y > self.top_goalpost().y:
            goal.sety(self.top_goalpost().y)
        elif ball.y < self.bottom_goalpost().y:
            goal.sety(self.bottom_goalpost().y)
        else:
            goal.sety(ball.y)
        result = toward(goal, ball)
        result.setr(ROBOT_RADIUS)
        result.add(goal)
        result.sub(self.me)
        return result.t

    def closest_opponent(self) -> Vec2:
        """The nearest opponent's vector itself (from the cached list), or a far dummy."""
        closest = Vec2(-99999, 0)
        for o in self.ego_opponents:
            if o.r < closest.r:
                closest = o
        return closest

    def closest_teammate(self) -> Vec2:
        closest = Vec2(-99999, 0)
        for m in self.ego_teammates:
            if m.r < closest.r:
                closest = m
        return closest

    def debug(self) -> None:
        """The original's (disabled) reports of a change in who is nearest our goal or the ball."""
        if DEBUG_CLOSEST_TO_OUR_GOAL and self.i_am_closest_to(self.ourgoal):
            if self.statics["who_closest_to_ourgoal"] != self.my_id():
                self.statics["who_closest_to_ourgoal"] = self.my_id()
                log.info("Robot %d at %s is closest to our goal", self.my_id(), self.me)
        if DEBUG_CLOSEST_TO_BALL and self.i_am_closest_to(self.ball):
            if self.statics["who_closest_to_ball"] != self.my_id():
                self.statics["who_closest_to_ball"] = self.my_id()
                log.info("Robot %d at %s is closest to ball", self.my_id(), self.me)

    # -- step ----------------------------------------------------------------------------------
    def act(self, heading: float, kick: bool) -> None:
        """Steer, full speed, and kick if asked and the ball is in the kicker."""
        robot = self.robot
        ts = self.curr_time
        robot.set_steer_heading(ts, heading)
        robot.set_speed(ts, 1.0)
        if robot.can_kick(ts) and kick:
            robot.kick(ts)

    def brian_step(self) -> int:
        """BrianTeam's own step (BriSpec's field players call it)."""
        self.set_instance_vars()
        self.debug()
        me = self.me
        kick_ball = False
        if self.i_have_the_ball():
            heading = toward(me, self.ball).t  # dribble at the ball
            if self.i_have_a_clear_shot() and toward(me, self.ego_theirgoal).r < 0.3:
                kick_ball = True
            elif self.i_am_in_my_goalbox():
                kick_ball = True
        elif self.i_am_closest_to(self.ball):
            heading = sett_heading(self.toward_behind_ball())
        elif self.i_am_closest_to(self.ourgoal) and ((me.x > 0) == self.i_am_on_west_team()):
            heading = toward(me, Vec2(0, 0)).t
        else:
            result = self.closest_opponent()
            if result.r < 2 * ROBOT_RADIUS:
                result.sett(result.t + PI)  # turns round the cached opponent vector itself
                heading = result.t
            else:
                result = self.closest_teammate()
                if result.r < 4 * ROBOT_RADIUS:
                    result.sett(result.t + PI)
                    heading = result.t
                else:
                    heading = toward(me, self.ball).t
        self.act(heading, kick_ball)
        return OK

    def step(self) -> int:
        return self.brian_step()

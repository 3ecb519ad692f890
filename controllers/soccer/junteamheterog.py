"""JunTeamHeteroG: a role-by-number team (TeamBots 2.0e ``JunTeamHeteroG``).

Of its several strategies the original plays only "dteam": player 0 is a *stopper* that runs at
the opponent nearest their goal (to hamper their goalie), players 1 and 2 are *centres* that hang
behind a point 24 cm up field of themselves (or dribble when nearest the ball), and players 3 and
4 are centres while nearest the centre spot and not the ball, else *dribblers*: line up behind the
ball toward their goal and, once roughly aligned, drive at the goal, kicking when facing it and
near it. Everybody but an aligned dribbler sidesteps a teammate or opponent within 8.4 cm. The
strategies nobody selects (goalkeeper, defender, tackler roles) are not ported.

Quirks kept (each can change games): the centre's "ball" is a *global* point with its length
negated, passed where an egocentric vector belongs; the dribbler compares the ball's heading with
a distance (``eball.t < 4 × RADIUS``); once a robot has asked to kick it keeps kicking whenever it
can, for the rest of the trial; vectors are rebuilt with ``sett``/``setr`` (not copied) where the
original does so; identity (not equality) decides whether the stopper's target is the nearest
opponent.

Java keeps the team's memory in ``static`` fields: the side, the strategy name, the number of
robots in each role, and ten steps of every player's location and role and of the ball. They
live in ``shared_state("JunTeamHeteroG")``, shared by every JunTeamHeteroG robot of the run (both
sides when both play it, indexed by player number as in Java) and reset by every robot's
``configure``, as the original's ``configure`` resets them. The side is therefore the side of the
last robot configured: in a JunTeamHeteroG-vs-itself game both teams play as East.

Deterministic: no random numbers, no clock. tbsim replays Java's games goal for goal in exact
mode (``tests/teams/test_teams1_reference_games.py``).
"""

from __future__ import annotations

import logging
from math import sqrt

from tbsim import jmath as jm
from tbsim.geometry.units import PI, PI2
from tbsim.geometry.vec2 import Vec2
from tbsim.kernel.control import OK, ControlSystem

log = logging.getLogger("tbsim.controllers.soccer.junteamheterog")

MEMORY = 10
PLAYERS = 5

UNDEFINED = -1
GOALKEEPER = 0
CENTER = 1
TACKLER = 2
DRIBBLER = 3
STOPPER = 4
DEFENDER = 5
#: Role number → name of its counter in the shared state.
ROLE_COUNTERS = {
    GOALKEEPER: "goalkeeper",
    CENTER: "center",
    TACKLER: "tackler",
    DRIBBLER: "dribbler",
    STOPPER: "stopper",
    DEFENDER: "defender",
}

INFINITY = 99999.0
XMAX = 1.3096740
XMIN = -1.3096740
WESTSIDE = -1
EASTSIDE = 1
MAXSPEED = 1.0

RADIUS = 0.06  # SocSmall.RADIUS
_AVOID = RADIUS * 1.4
_BEHIND = -RADIUS * 1.8
_CENTER_LEAD = 4 * RADIUS
_ALIGNED = PI / 10
_FACING = PI / 8
_KICK_RANGE = RADIUS * 15
_HALF_PI = PI / 2


def _polar_copy(src: Vec2) -> Vec2:
    """``v = Vec2(0, 0); v.sett(src.t); v.setr(src.r)``: src rebuilt from its polar form.

    The x and y that sett computes from r = 0 are overwritten by setr, so only sett's [0, 2π]
    loops are done here before setr: the same four fields, two trig calls fewer.
    """
    t = src.t
    while t > PI2:
        t -= PI2
    while t < 0.0:
        t += PI2
    v = Vec2.raw(0.0, 0.0, t, 0.0)
    v.setr(src.r)
    return v


def _fresh_statics() -> dict:
    return {
        "cstrategy": "begin",
        "goalkeeper": 0,
        "center": 0,
        "tackler": 0,
        "dribbler": 0,
        "stopper": 0,
        "defender": 0,
        "ball_locations": [Vec2(0.0, 0.0) for _ in range(MEMORY)],
        "player_locations": [[Vec2(0.0, 0.0) for _ in range(MEMORY)] for _ in range(PLAYERS)],
        "player_positions": [[UNDEFINED] * MEMORY for _ in range(PLAYERS)],
        "side": 0,  # set by configure
    }


class JunTeamHeteroG(ControlSystem):
    """TeamBots' JunTeamHeteroG (the "dteam" strategy), with its static memory run-owned."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    robot_kind = "SocSmall"

    def configure(self) -> None:
        robot = self.robot
        self.ctime = robot.get_time()
        shared = self.shared = self.context.shared_state("JunTeamHeteroG")
        shared.clear()  # every robot's configure re-initialises the statics
        shared.update(_fresh_statics())
        shared["side"] = WESTSIDE if robot.get_our_goal(self.ctime).x < 0 else EASTSIDE
        self.nextmove = Vec2(0.0, 0.0)
        self.attemptkick = False
        self.nextposition = 0

    # -- sensing -------------------------------------------------------------------------------
    def update_sensors(self) -> None:
        robot = self.robot
        ts = self.ctime = robot.get_time()
        self.mynumber = robot.get_player_number(ts)
        gplayer = self.gplayer = robot.get_position(ts)
        self.eball = robot.get_ball(ts)
        self.gball = _polar_copy(self.eball)
        self.gball.add(gplayer)
        self.eourgoal = robot.get_our_goal(ts)
        self.gourgoal = _polar_copy(self.eourgoal)
        self.gourgoal.add(gplayer)
        self.eoppgoal = robot.get_opponents_goal(ts)
        self.goppgoal = _polar_copy(self.eoppgoal)
        self.goppgoal.add(gplayer)
        self.eourteam = robot.get_teammates(ts)
        self.eoppteam = robot.get_opponents(ts)
        self.eteammate = _nearest(self.eourteam)
        self.eopponent = _nearest(self.eoppteam)

    # -- proximity -----------------------------------------------------------------------------
    def closest_to(self, gplayer: Vec2, tx: float, ty: float) -> bool:
        """No teammate is strictly nearer than me to the global point (tx, ty)."""
        x = gplayer.x - tx
        y = gplayer.y - ty
        mine = sqrt(x * x + y * y)
        for m in self.eourteam:
            x = (m.x + gplayer.x) - tx
            y = (m.y + gplayer.y) - ty
            if sqrt(x * x + y * y) < mine:
                return False
        return True

    def closest_to_ball(self) -> bool:
        return self.closest_to(self.gplayer, self.gball.x, self.gball.y)

    def closest_to_center(self) -> bool:
        return self.closest_to(self.gplayer, 0.0, 0.0)

    def near_goal_zone(self, p: Vec2) -> bool:
        if self.shared["side"] == WESTSIDE:
            return p.x < XMIN / 2
        return XMAX / 2 < p.x

    def near_center_zone(self, p: Vec2) -> bool:
        if self.shared["side"] == WESTSIDE:
            return XMIN / 2 < p.x and p.x < 0.0
        return 0.0 < p.x and XMAX / 2 < p.x

    # -- roles ---------------------------------------------------------------------------------
    def play_stopper(self) -> None:
        """Run at the point 6 cm from their goalie (the opponent nearest their goal) toward it."""
        self.robot.set_display_string("Stopper")
        self.nextposition = STOPPER
        keeper = _closest_to(self.eoppteam, self.eoppgoal)
        g = self.eoppgoal  # modified in place, as in the original
        g.sub(keeper)
        g.setr(RADIUS)
        g.add(keeper)
        self.nextmove.sett(g.t)
        self.nextmove.setr(MAXSPEED)
        if keeper is not self.eopponent:
            self.avoid_collision()

    def play_center(self) -> None:
        self.robot.set_display_string("Center")
        self.nextposition = CENTER
        field = self.robot.get_position(self.ctime)
        if self.shared["side"] == WESTSIDE:
            field.setx(field.x + _CENTER_LEAD)
        else:
            field.setx(field.x - _CENTER_LEAD)
        field.setr(-field.r)
        if self.closest_to_ball():
            self.play_dribbler()
        else:
            self.move_behind(field, self.eoppgoal)
            self.avoid_collision()

    def play_dribbler(self) -> None:
        robot = self.robot
        robot.set_display_string("Dribbler")
        self.nextposition = DRIBBLER
        eball = self.eball
        goal = self.eoppgoal
        if abs(eball.t - goal.t) < _ALIGNED and eball.t < RADIUS * 4:
            self.nextmove.sett(goal.t)
            self.nextmove.setr(MAXSPEED)
            if (
                abs(robot.get_steer_heading(self.ctime) - goal.t) < _FACING
                and goal.r < _KICK_RANGE
                and not self.near_goal_zone(self.gplayer)
                and not self.near_center_zone(self.gplayer)
            ):
                self.attemptkick = True
        else:
            self.move_behind(eball, goal)
            self.avoid_collision()

    # -- movement ------------------------------------------------------------------------------
    def move_behind(self, eball: Vec2, etarget: Vec2) -> None:
        """Head for 10.8 cm behind ``eball`` as seen from ``etarget``, or sideways if in front."""
        bp = _polar_copy(etarget)
        bp.sub(eball)
        bp.setr(_BEHIND)
        diff = abs(eball.t - bp.t)
        behind = jm.cos(diff)
        pointside = jm.sin(diff)
        if behind > 0:
            if pointside > 0:
                bp.sett(bp.t + _HALF_PI)
            else:
                bp.sett(bp.t - _HALF_PI)
        nm = self.nextmove
        nm.sett(eball.t)
        nm.setr(eball.r)
        nm.add(bp)
        nm.setr(MAXSPEED)

    def avoid_collision(self) -> None:
        nm = self.nextmove
        for near in (self.eteammate, self.eopponent):
            if near.r < _AVOID:
                nm.setx(-near.x)
                nm.sety(-near.y)
                nm.setr(MAXSPEED)
                return

    # -- strategy and actuators ----------------------------------------------------------------
    def dteam(self) -> None:
        self.shared["cstrategy"] = "dteam"
        n = self.mynumber
        if n == 0:
            self.play_stopper()
        elif n == 1 or n == 2:
            self.play_center()
        elif self.closest_to_center() and not self.closest_to_ball():
            self.play_center()
        else:
            self.play_dribbler()

    def update_actuators(self) -> None:
        robot = self.robot
        ts = self.ctime
        robot.set_steer_heading(ts, self.nextmove.t)
        robot.set_speed(ts, self.nextmove.r)
        if self.attemptkick and robot.can_kick(ts):
            robot.kick(ts)
        self.record_location()
        self.record_ball()
        self.update_positions(self.nextposition)
        self.record_position(self.nextposition)

    def step(self) -> int:
        self.update_sensors()
        self.dteam()
        self.update_actuators()
        return OK

    # -- the shared memory ---------------------------------------------------------------------
    def record_location(self) -> None:
        """Shift my row of the location memory and add my position (rebuilt from polar form).

        The original copies each slot's t and r into its neighbour with sett/setr; since every
        slot was itself built that way, the copy has the same four fields, so a list shift is
        the same memory bit for bit.
        """
        row = self.shared["player_locations"][self.mynumber]
        last = row.pop(0)
        last.sett(self.gplayer.t)
        last.setr(self.gplayer.r)
        row.append(last)

    def record_ball(self) -> None:
        balls = self.shared["ball_locations"]
        balls.pop(0)
        balls.append(self.gball)  # the vector itself, as the original stores it

    def last_position(self) -> int:
        return self.shared["player_positions"][self.mynumber][MEMORY - 1]

    def record_position(self, role: int) -> None:
        row = self.shared["player_positions"][self.mynumber]
        row.pop(0)
        row.append(role)

    def update_positions(self, role: int) -> None:
        """Count a robot into its new role and out of its last one, when the role changed."""
        shared = self.shared
        last = self.last_position()
        name = ROLE_COUNTERS.get(role)
        if name is not None and last != role:
            shared[name] += 1
            old = ROLE_COUNTERS.get(last)
            if old is not None:
                shared[old] -= 1


def _nearest(vectors: list[Vec2]) -> Vec2:
    """The shortest vector itself (the first of equals), or a far dummy when there is none."""
    closest = Vec2(INFINITY, 0.0)
    for v in vectors:
        if v.r < closest.r:
            closest = v
    return closest


def _closest_to(objects: list[Vec2], point: Vec2) -> Vec2:
    """The object (itself) nearest ``point``, its distance measured from its polar rebuild."""
    dist = INFINITY
    result = Vec2(0.0, 0.0)
    for o in objects:
        temp = _polar_copy(o)  # the original reuses one vector: sett then setr, the same fields
        temp.sub(point)
        if temp.r < dist:
            result = o
            dist = temp.r
    return result

"""PermHomoG: Gita Sukthankar's homogeneous team that assigns five posts by least total travel.

Every robot, every step, works out five posts from its own egocentric view: the *kick spot* (one
radius behind the ball on the line from their goal), the *defence spot* (halfway between the ball
and our goal), the *block spot* (halfway between the ball and the opponent nearest to the ball),
the *goalie spot* (our goal line at the ball's y) and the *back spot* (five radii behind the
ball). It then tries all 120 ways of giving the posts to the team (itself first, then its
teammates in sensor order), in TeamBots' own table order, keeps the first with the least summed
distance, and steers for the post it gave itself. Each robot solves the assignment alone, so the
team never agrees on it exactly.

Within half a radius of its post it stops and faces their goal; otherwise it goes at full speed,
turned by π/8 (sign by the parity of the chosen row) when the ball, a teammate or an opponent is
within two radii and less than π/8 off its course. It kicks only when the ball lies toward their
goal. With no teammate in sight (step 0, when the sensors' caches are still empty) it does
nothing at all, so step 0 leaves the initial commands. Deterministic (no randomness).

Exactness: the 120 × 5 distances are summed in Java's order (one row at a time, left to right)
with numpy's elementwise IEEE additions, and the first minimum wins, as in the original's strict
``<`` scan.
"""

from __future__ import annotations

import itertools
from math import sqrt

import numpy as np

from tbsim.geometry.vec2 import PI, Vec2
from tbsim.kernel.control import OK, ControlSystem

RADIUS = 0.06
TEAM_SIZE = 5
#: The original's scan starts from this "no row yet" total.
_NO_ROW = 9999.0
_EIGHTH_PI = PI / 8


def permutation_table() -> list[tuple[int, ...]]:
    """TeamBots' 120-row table of post assignments, in its order.

    Row ``j0·24 + j1·6 + j2·2 + j3`` puts post 0 on the ``j0``-th free robot slot, post 1 on the
    ``j1``-th slot still free, and so on; entry ``i`` of a row is robot ``i``'s post.
    """
    rows = []
    for choice in itertools.product(range(5), range(4), range(3), range(2), range(1)):
        row: list[int | None] = [None] * TEAM_SIZE
        for post, j in enumerate(choice):
            free = [k for k, p in enumerate(row) if p is None]
            row[free[j]] = post
        rows.append(tuple(p for p in row if p is not None))
    return rows


PERMUTATIONS = permutation_table()
#: (5, 120): for robot i and row k, the flat index ``i·5 + post`` into the distance matrix.
_TERM_INDEX = np.ascontiguousarray(
    (np.arange(TEAM_SIZE)[None, :] * TEAM_SIZE + np.array(PERMUTATIONS, dtype=np.intp)).T
)


def best_assignment(team: list[Vec2], posts: list[Vec2]) -> int:
    """Index of the first table row with the least summed robot-to-post distance.

    A distance is ``Vec2(a).sub(b).r``: ``sqrt(dx·dx + dy·dy)``; a row's total adds robot 0's
    distance first. A row whose total is not below 9999 (or is NaN) never wins; if none wins,
    row 0.
    """
    t = np.array([(v.x, v.y) for v in team])
    p = np.array([(v.x, v.y) for v in posts])
    d = t[:, None, :] - p[None, :, :]
    d *= d
    terms = np.sqrt(d[:, :, 0] + d[:, :, 1]).ravel()[_TERM_INDEX]
    total = terms[0] + terms[1]
    total += terms[2]
    total += terms[3]
    total += terms[4]
    best = int(total.argmin())
    if total[best] < _NO_ROW:  # false for NaN: then scan as the original does
        return best
    best = 0
    least = _NO_ROW
    for row, value in enumerate(total.tolist()):
        if value < least:
            best = row
            least = value
    return best


def _half_of_sum(a: Vec2, b: Vec2) -> Vec2:
    """``Vec2(a.x, a.y)`` plus ``b``, its length halved through setr (the original's midpoints)."""
    v = Vec2(a.x, a.y)
    v.add(b)
    v.setr(v.r / 2)
    return v


def _behind_ball(ball: Vec2, theirgoal: Vec2, distance: float) -> Vec2:
    spot = Vec2(ball.x, ball.y)
    spot.sub(theirgoal)
    spot.setr(distance)
    spot.add(ball)
    return spot


def _in_the_way(v: Vec2, course: float) -> bool:
    return v.r < 2 * RADIUS and abs(v.t - course) < _EIGHTH_PI


class PermHomoG(ControlSystem):
    """TeamBots' PermHomoG: every robot re-solves the five-post assignment each step."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    robot_kind = "SocSmall"

    def step(self) -> int:
        robot = self.robot
        ts = robot.get_time()
        ball = robot.get_ball(ts)
        robot.get_position(ts)
        ourgoal = robot.get_our_goal(ts)
        theirgoal = robot.get_opponents_goal(ts)
        mates = robot.get_teammates(ts)
        opponents = robot.get_opponents(ts)
        robot.get_steer_heading(ts)

        behind_ball = ball.x * theirgoal.x > 0
        defspot = _half_of_sum(ball, ourgoal)

        # the opponent nearest to the ball (default: the unit vector East)
        nearest = 99999.0
        danger = Vec2()
        for o in opponents:
            dx = o.x - ball.x
            dy = o.y - ball.y
            d = sqrt(dx * dx + dy * dy)
            if d < nearest:
                nearest = d
                danger = o
        blockspot = _half_of_sum(ball, danger)

        kickspot = _behind_ball(ball, theirgoal, RADIUS)
        goalie = Vec2(ourgoal.x, ball.y)
        backspot = _behind_ball(ball, theirgoal, RADIUS * 5)

        if not mates:
            return OK
        if len(mates) != TEAM_SIZE - 1:
            raise RuntimeError(
                f"PermHomoG needs exactly {TEAM_SIZE - 1} teammates in sight, sees {len(mates)} "
                "(TeamBots fails here with an array error)"
            )
        team = [Vec2(0, 0)] + mates
        posts = [kickspot, defspot, blockspot, goalie, backspot]
        strategy = best_assignment(team, posts)
        result = posts[PERMUTATIONS[strategy][0]]

        if behind_ball and robot.can_kick(ts):
            robot.kick(ts)
        robot.set_display_string(str(PERMUTATIONS[strategy][0]))

        if result.r < 0.5 * RADIUS:
            robot.set_speed(ts, 0.0)
            robot.set_steer_heading(ts, theirgoal.t)
        else:
            course = result.t
            blocked = _in_the_way(ball, course)
            if not blocked:
                blocked = any(_in_the_way(m, course) for m in mates)
            if not blocked:
                blocked = any(_in_the_way(o, course) for o in opponents)
            offset = -1 * PI / 8 if blocked else 0.0
            offset = offset if strategy % 2 == 0 else -offset
            robot.set_steer_heading(ts, course + offset)
            robot.set_speed(ts, 1.0)
        return OK

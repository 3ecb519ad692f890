"""AIKHomoG's angular obstacle list and "free direction" search (stock-teams §7.9).

Each nearby player becomes an :class:`Obstacle`: the pair of headings (left, right) that a robot
must avoid to pass it with clearance. The obstacles are kept in an ordered list by an insertion
rule with the original's quirks (an insertion that duplicates elements, merges that carry the
merged obstacle leftward, removal by object identity). The free direction is the wanted heading,
or, if the first obstacle covers it, that obstacle's nearer edge.

All angle comparisons are raw (no wrapping): the original mixes atan2 values with headings in
[0, 2π], and the games depend on exactly those comparisons.
"""

from __future__ import annotations

import math

from tbsim import jmath as jm
from tbsim.geometry.units import PI
from tbsim.geometry.vec2 import Vec2

from tbsim.controllers.soccer.jsemantics import acos, cos, rad_to_deg_int

RADIUS = 0.06
#: Clearance radius round a player: (0.06 + 0.06) + 0.02 = 0.13999999999999999 (not 0.14).
CLEARANCE = RADIUS + RADIUS + 0.02
#: A player nearer than 2 × 0.06 + 0.02 (= 0.13999999999999999) is always an obstacle.
NEAR = 2 * RADIUS + 0.02
#: (1.1 × π) / 2.0 = 1.7278759594743864: the edge angle round a player inside the clearance.
WIDE = (1.1 * PI) / 2.0
_HALF_PI = PI / 2.0


class Obstacle:
    """An angular interval (left, right) to keep out of; compared by identity, not value."""

    __slots__ = ("left", "right")

    def __init__(self, left: float, right: float) -> None:
        self.left = left
        self.right = right


def angle_a(a: float, b: float) -> float:
    """The unsigned angle between two headings: acos(cos(a − b)), in [0, π]."""
    try:
        return jm.acos(jm.cos(a - b))
    except ValueError:  # an infinite difference: Java's NaN, through the wrappers
        return acos(cos(a - b))


def obscures(left: float, right: float, a: float) -> bool:
    """Whether the interval (left, right) covers heading ``a`` (raw comparisons).

    The original first splits on the signs of the edges (``left × right < 0``, then ``left > 0``);
    with mixed signs, ``left > 0`` is the same test as ``left > right``, so every branch comes
    down to: between the edges if ``left > right``, else outside them (also for NaN and ±∞).
    """
    if left > right:
        return left > a > right
    return left > a or a > right


def compare(o: Obstacle, other: Obstacle) -> int:
    """0 if the two overlap, else +1 or −1 by which edges are nearer.

    The four ``obscures`` tests are written out (pure comparisons, so their order is free).
    """
    ol = o.left
    orr = o.right
    pl = other.left
    pr = other.right
    if ol > orr:
        if ol > pl > orr or ol > pr > orr:
            return 0
    elif ol > pl or pl > orr or ol > pr or pr > orr:
        return 0
    if pl > pr:
        if pl > ol > pr or pl > orr > pr:
            return 0
    elif pl > ol or ol > pr or pl > orr or orr > pr:
        return 0
    return 1 if angle_a(ol, pr) < angle_a(orr, pl) else -1


def merge_into(o: Obstacle, other: Obstacle) -> None:
    """Widen ``o`` by the edges of ``other`` that cover o's edges."""
    if obscures(other.left, other.right, o.left):
        o.left = other.left
    if obscures(other.left, other.right, o.right):
        o.right = other.right


def list_add(obstacles: list[Obstacle], o: Obstacle) -> None:
    """Insert ``o`` into the ordered list, with the original's duplicating insertion."""
    if not obstacles:
        obstacles.append(o)
        return
    i = len(obstacles) - 1
    while i >= 0:
        tmp = obstacles[i]
        c = compare(o, tmp)
        if c < 0:
            obstacles.insert(i + 1, tmp)
            if i == 0:
                obstacles[0] = o
        elif c > 0:
            obstacles.insert(i + 1, o)
            break
        else:
            merge_into(tmp, o)
            if i > 0:
                for j, item in enumerate(obstacles):
                    if item is tmp:
                        del obstacles[j]
                        break
                o = tmp
        i -= 1


def new_obstacle(g: Vec2, p: Vec2) -> Obstacle:
    """The obstacle that player ``p`` (a centre vector) makes for heading toward ``g``.

    Each edge is the heading of Vec2(d cos t, d sin t), plus ``p`` when the player is outside
    the clearance (a zero sum keeps the first vector's heading, as Vec2.add does).
    """
    sin = jm.sin
    cos = jm.cos
    atan2 = jm.atan2
    cp = g.x * p.y - g.y * p.x
    d = CLEARANCE
    wide = WIDE
    pi = PI
    outside = p.r > d
    if cp >= 0.0:
        t1 = g.t - _HALF_PI if outside else p.t - wide
        t2 = g.t + pi if outside else p.t + wide
    else:
        t1 = g.t + _HALF_PI if outside else p.t + wide
        t2 = g.t + pi if outside else p.t - wide
    x1 = d * cos(t1)
    y1 = d * sin(t1)
    x2 = d * cos(t2)
    y2 = d * sin(t2)
    if outside:
        px = p.x
        py = p.y
        sx = x1 + px
        sy = y1 + py
        h1 = atan2(sy, sx) if math.sqrt(sx * sx + sy * sy) > 0.0 else atan2(y1, x1)
        sx = x2 + px
        sy = y2 + py
        h2 = atan2(sy, sx) if math.sqrt(sx * sx + sy * sy) > 0.0 else atan2(y2, x2)
    else:
        h1 = atan2(y1, x1)
        h2 = atan2(y2, x2)
    o = Obstacle.__new__(Obstacle)  # fields set directly: a C allocation when compiled
    if cp >= 0.0:
        o.left = h2
        o.right = h1
    else:
        o.left = h1
        o.right = h2
    return o


def free_direction(
    goal: Vec2, rng: float, opponents: list[Vec2], mates: list[Vec2]
) -> tuple[float, list[Obstacle]]:
    """A heading toward ``goal`` past the players in the way, and the obstacle list it used.

    ``opponents`` are the sensor's surface vectors (left untouched: the robot shares that list),
    ``mates`` centre vectors; opponents come first (the original's order). A player is in the way
    when its centre is nearer than NEAR, or nearer than ``rng`` and than the goal and closer to the
    goal than I am. A surface vector becomes a centre vector as in the original: clone, then
    setr(r + 0.06); that is done only for the players the distance tests need it for.
    """
    obstacles: list[Obstacle] = []
    radius = RADIUS  # the constants as locals: C doubles when compiled
    near = NEAR
    gx = goal.x
    gy = goal.y
    gr = goal.r
    near_r = gr + radius
    for q in opponents:
        pr = q.r + radius
        if pr < near or (pr < rng and pr < near_r):
            p = q.clone()
            p.setr(pr)
            if pr < near:
                list_add(obstacles, new_obstacle(goal, p))
            else:
                dx = gx - p.x
                dy = gy - p.y
                if math.sqrt(dx * dx + dy * dy) < gr:
                    list_add(obstacles, new_obstacle(goal, p))
    for p in mates:
        pr = p.r
        if pr < near:
            list_add(obstacles, new_obstacle(goal, p))
        elif pr < rng and pr < near_r:
            dx = gx - p.x
            dy = gy - p.y
            if math.sqrt(dx * dx + dy * dy) < gr:
                list_add(obstacles, new_obstacle(goal, p))
    heading = goal.t
    if obstacles:
        first = obstacles[0]
        last = obstacles[-1]
        if obscures(first.left, last.right, heading) and obscures(
            first.left, first.right, heading
        ):
            if angle_a(heading, first.left) < angle_a(first.right, heading):
                heading = first.left
            else:
                heading = first.right
    return heading, obstacles


def obstacle_list_text(obstacles: list[Obstacle]) -> str:
    """The display form of an obstacle list: {[left,right] [left,right] ...} in degrees."""
    parts = []  # a loop, not a generator expression: no generator object per step when compiled
    for o in obstacles:
        parts.append(f"[{rad_to_deg_int(o.left)},{rad_to_deg_int(o.right)}]")
    return "{" + " ".join(parts) + "}"

"""A literal transcription of the N150 pseudo-code (forage spec §1.4–1.6) with Vec2 objects.

No caches, no inlining, no prefilters: every object is asked through its generic
``closest_point`` / ``get_center``. Tests patch these functions onto robots of a second world and
check that the optimised robot produces the same bits.
"""

from __future__ import annotations

from tbsim.geometry.units import best_turn_rad, clip_rad
from tbsim.geometry.vec2 import Vec2

RADIUS = 0.247
MAX_STEER = 0.7854
MAX_TURRET = 0.7854


def _steer(r) -> Vec2:
    return Vec2.raw(r.sx, r.sy, r.st, r.sr)


def _set_steer(r, v: Vec2) -> None:
    r.sx, r.sy, r.st, r.sr = v.x, v.y, v.t, v.r


def gripper_point(r) -> Vec2:
    g = Vec2(RADIUS, 0.0)
    g.sett(r.turret)
    g.add(Vec2(r.x, r.y))
    return g


def take_step(r, dt, world) -> None:
    objs = world.objects
    r.time += dt
    d = dt / 1000.0
    steer = _steer(r)
    sturn = best_turn_rad(steer.t, r.desired_heading)
    if abs(sturn) > MAX_STEER * d:
        sturn = -MAX_STEER * d if sturn < 0 else MAX_STEER * d
    steer.sett(steer.t + sturn)
    _set_steer(r, steer)
    tturn = best_turn_rad(r.turret, r.desired_turret_heading)
    if abs(tturn) > MAX_TURRET * d:
        tturn = -MAX_TURRET * d if tturn < 0 else MAX_TURRET * d
    r.turret = clip_rad(r.turret + tturn)
    velocity = Vec2(steer.x, steer.y)
    if r.in_reverse:
        velocity.setr(-r.base_speed * r.last_traversability * r.desired_speed)
    else:
        velocity.setr(r.base_speed * r.last_traversability * r.desired_speed)
    mvstep = Vec2(velocity.x, velocity.y)
    mvstep.setr(mvstep.r * d)
    position = Vec2(r.x, r.y)
    pp = Vec2(position.x, position.y)
    pp.add(mvstep)
    if pp.x + RADIUS > r.right:
        position.setx(r.right - RADIUS)
        velocity.setx(0)
        mvstep.setx(0)
    elif pp.x - RADIUS < r.left:
        position.setx(r.left + RADIUS)
        velocity.setx(0)
        mvstep.setx(0)
    if pp.y + RADIUS > r.top:
        position.sety(r.top - RADIUS)
        velocity.sety(0)
        mvstep.sety(0)
    elif pp.y - RADIUS < r.bottom:
        position.sety(r.bottom + RADIUS)
        velocity.sety(0)
        mvstep.sety(0)
    pp = Vec2(position.x, position.y)
    moveok = True
    r.last_traversability = 1.0
    pp.add(mvstep)
    for o in objs:
        if o.is_obstacle and o.id != r.id:
            if o.closest_point(pp.x, pp.y).r < RADIUS:
                moveok = False
                break
        elif o.is_terrain:
            if o.closest_point(pp.x, pp.y).r == 0:
                r.last_traversability = o.traversability
    if moveok:
        position.add(mvstep)
    r.x, r.y = position.x, position.y
    for o in objs:
        if o.is_pushable and o.id != r.id:
            tmp = o.closest_point(pp.x, pp.y)
            if tmp.r < RADIUS:
                tmp.setr(RADIUS - tmp.r)
                o.push(tmp, velocity)
    if r.trigger_mode:
        set_gripper_fingers(r, -1, -1)


def set_gripper_fingers(r, ts, g) -> None:
    objs = r.world.objects
    if g >= 1:
        g = 1
        r.gripper_closed = False
        r.trigger_mode = False
    if g == 0:
        r.trigger_mode = False
    if g < 0:
        g = 1
        r.trigger_mode = True
        r.gripper_closed = False
    if (g == 0 or r.trigger_mode) and not r.gripper_closed and r.in_gripper is None:
        gpos = gripper_point(r)
        for o in objs:
            if o is r:
                continue
            if o.get_center(gpos.x, gpos.y).r < 0.06 and o.is_pickupable and o.vision_class >= 0:
                r.in_gripper = o
                o.pick_up(r)
                r.trigger_mode = False
                r.gripper_closed = True
                break
    elif g == 1:
        if r.in_gripper is not None:
            gpos = gripper_point(r)
            r.in_gripper.put_down(gpos.x, gpos.y)
            r.in_gripper = None
        r.gripper_closed = False
        r.trigger_mode = False
    if g == 0:
        r.trigger_mode = False
        r.gripper_closed = True


def get_obstacles(r, ts):
    if ts > r._obst_last or ts == -1:
        r._obst = []
        for o in r.world.objects:
            if o.is_obstacle and o is not r:
                p = o.closest_point(r.x, r.y)
                if p.r < r.obstacle_range:
                    r._obst.append(p)
        if ts != -1:
            r._obst_last = ts
    return [Vec2(p.x, p.y) for p in r._obst]


def get_visual_objects(r, ts, ch):
    if ts > r._vis_last or ch != r._vis_channel or ts == -1:
        r._vis_channel = ch
        if ts != -1:
            r._vis_last = ts
        r._vis = []
        for o in r.world.objects:
            if o.vision_class == ch and o.id != r.id:
                v = o.get_center(r.x, r.y)
                if v.r < 1.4 and abs(best_turn_rad(r.turret, v.t)) < 0.8726646259971648:
                    r._vis.append(v)
    return [Vec2(v.x, v.y) for v in r._vis]


def get_object_in_gripper(r, ts):
    if ts > r._grip_last or ts == -1:
        if ts != -1:
            r._grip_last = ts
        if r.in_gripper is not None:
            r._grip_class = r.in_gripper.vision_class
        else:
            r._grip_class = -1
            gpos = gripper_point(r)
            for o in r.world.objects:
                if o is not r and o.vision_class >= 0 and o.get_center(gpos.x, gpos.y).r < 0.06:
                    r._grip_class = o.vision_class
                    break
    return r._grip_class


def make_literal(robot) -> None:
    """Replace an N150 robot's optimised methods by the literal ones (on this instance)."""
    robot.step = lambda dt, world: take_step(robot, dt, world)
    robot.set_gripper_fingers = lambda ts, g: set_gripper_fingers(robot, ts, g)
    robot.get_obstacles = lambda ts: get_obstacles(robot, ts)
    robot.get_visual_objects = lambda ts, ch: get_visual_objects(robot, ts, ch)
    robot.get_object_in_gripper = lambda ts: get_object_in_gripper(robot, ts)

"""Build small soccer worlds directly from objects (no .dsc), for physics tests."""

from __future__ import annotations

from tbsim import jmath
from tbsim.kernel.world import World
from tbsim.objects.obstacle import ObstacleInvisibleSim
from tbsim.soccer.ball import GolfBallNoiseSim, GolfBallSim
from tbsim.soccer.field import SocFieldSmallSim
from tbsim.soccer.robot import SocSmallSim

CORNERS = ((2.047, 1.4396), (-2.047, 1.4396), (2.047, -1.4396), (-2.047, -1.4396))


def make_world(robots=(), noisy=False, seed=3, corners=True, math="exact"):
    """Stock layout: field, corners, ball (id 5 with corners), then robots given as (x, vision_class)."""
    jmath.use(math)
    world = World(bounds=(-1.47, 1.47, -0.8625, 0.8625))
    objs = []
    s = seed
    field = SocFieldSmallSim()
    field.init(0, 0, 0, 0, 0x009000, 0, 0, len(objs), s)
    objs.append(field)
    s += 1
    if corners:
        for x, y in CORNERS:
            o = ObstacleInvisibleSim()
            o.init(x, y, 0, 1.0, 0, 0, 0, len(objs), s)
            objs.append(o)
            s += 1
    ball = (GolfBallNoiseSim if noisy else GolfBallSim)()
    ball.init(0, 0, 0, 0.02, 0xF0B000, 0, 3, len(objs), s)
    objs.append(ball)
    s += 1
    rs = []
    for x, vc in robots:
        r = SocSmallSim()
        r.init(x, 0, 0, 0, 0, 0, vc, len(objs), s)
        s += 2
        objs.append(r)
        rs.append(r)
    world.objects = objs
    world.robots = rs
    world.ball = ball
    world.movers = [o for o in objs if o.has_dynamics]
    for o in objs:
        if hasattr(o, "bind"):
            o.bind(world)
    for o in objs:
        o.step(0, world)
    return world, ball, rs


def physics_step(world, dt=50):
    for o in world.movers:
        o.step(dt, world)
    world.sim_time += dt


def place_robot(r, x, y, heading):
    """Put a robot somewhere with a given heading (test set-up only)."""
    r.x = x
    r.y = y
    r.sx = r.sr * jmath.cos(heading)
    r.sy = r.sr * jmath.sin(heading)
    r.st = heading
    r._steer_version += 1
    r._steer_synced = True
    r.desired_heading = heading


def set_ball(ball, x, y, vx=0.0, vy=0.0):
    from math import sqrt

    ball.x = x
    ball.y = y
    ball._pt_dirty = True
    ball._p_reset = False
    ball.vx = vx
    ball.vy = vy
    ball.vr = sqrt(vx * vx + vy * vy)
    ball.vt = jmath.atan2(vy, vx)
    ball._v_synced = False
    ball.avg = 1.0  # away from the stuck threshold

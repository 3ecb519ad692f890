"""Build small forage worlds straight from objects (no .dsc), the way the loader does."""

from __future__ import annotations

from tbsim import jmath
from tbsim.forage.robot import MultiForageN150Sim
from tbsim.kernel.context import RunContext
from tbsim.kernel.world import World


def make_world(objects, math="exact", seed=3):
    """``objects`` are (class, init-args) pairs: init-args are (x, y, theta, r, vision_class) for
    ``object`` lines, ("line", x1, y1, x2, y2, r, vision_class) for ``linearobject`` lines.
    Returns the world with ids and seeds in order, bound, after the load-time zero step."""
    jmath.use(math)
    world = World(bounds=(-5.0, 5.0, -5.0, 5.0))
    world.context = RunContext(math=math, seed=seed)  # the run's seeded streams (squiggle balls)
    s = seed
    for cls, args in objects:
        o = cls()
        ident = len(world.objects)
        if args and args[0] == "line":
            _, x1, y1, x2, y2, r, vc = args
            o.init_linear(x1, y1, x2, y2, r, 0xC0C0C0, 0, vc, ident, s)
            s += 1
        else:
            x, y, theta, r, vc = args
            o.init(x, y, theta, r, 0x0000FF, 0, vc, ident, s)
            s += 2 if o.is_robot else 1
        world.objects.append(o)
        if o.is_robot:
            world.robots.append(o)
    world.movers = [o for o in world.objects if o.has_dynamics]
    for o in world.objects:
        if hasattr(o, "bind"):
            o.bind(world)
    for o in world.objects:
        o.step(0, world)
    return world


def robot_at(x=0.0, y=0.0, theta=0.0, vc=2):
    return (MultiForageN150Sim, (x, y, theta, 0.0, vc))


def physics_step(world, dt=100):
    for o in world.movers:
        o.step(dt, world)
    world.sim_time += dt

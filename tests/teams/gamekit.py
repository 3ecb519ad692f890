"""Play stock-layout games of two stock teams (the robocup.dsc world, built from objects).

The world is the one ``descriptions/robocup.dsc`` describes, with ids and seeds handed out in file
order (stock-teams §10): field, four corner discs, the noisy ball (id 5, seed = dsc seed + 5),
West robot lines (ids 6–10), then East (11–15), one control system per robot line. The loop is the
kernel's: every control system in id order, then every object's physics, 12 001 steps of 50 ms.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from tbsim import jmath
from tbsim.controllers.stock import STOCK_TEAMS
from tbsim.kernel.world import World
from tbsim.objects.obstacle import ObstacleInvisibleSim
from tbsim.soccer.ball import GolfBallNoiseSim
from tbsim.soccer.field import SocFieldSmallSim
from tbsim.soccer.robot import SocSmallSim

CORNERS = ((2.047, 1.4396), (-2.047, 1.4396), (2.047, -1.4396), (-2.047, -1.4396))
#: The robot lines' x as written in robocup.dsc (only the sign matters: the side).
WEST_X = (-1.2, -0.5, -0.15, -0.15, -0.15)
EAST_X = (1.2, 0.5, 0.15, 0.15, 0.15)
STEPS = 12001
DT = 50


@dataclass
class Game:
    world: World
    ball: GolfBallNoiseSim
    robots: list[SocSmallSim]
    controllers: list
    kicks: dict[int, int] = field(default_factory=dict)
    steps: int = 0


def new_game(west: str, east: str, seed: int = 3, math: str = "exact") -> Game:
    """The stock world with ``west`` and ``east`` teams, configured and ready for step 0."""
    jmath.use(math)
    world = World(bounds=(-1.47, 1.47, -0.8625, 0.8625))
    s = seed
    objs: list = []
    fld = SocFieldSmallSim()
    fld.init(0, 0, 0, 0, 0x009000, 0, 0, len(objs), s)
    objs.append(fld)
    s += 1
    for x, y in CORNERS:
        o = ObstacleInvisibleSim()
        o.init(x, y, 0, 1.0, 0, 0, 0, len(objs), s)
        objs.append(o)
        s += 1
    ball = GolfBallNoiseSim()
    ball.init(0, 0, 0, 0.02, 0xF0B000, 0, 3, len(objs), s)
    objs.append(ball)
    s += 1
    robots = []
    controllers = []
    for team, xs, vision in ((west, WEST_X, 1), (east, EAST_X, 2)):
        for x in xs:
            r = SocSmallSim()
            r.init(x, 0.0, 0, 0, 0, 0, vision, len(objs), s)
            s += 1
            c = STOCK_TEAMS[team]()
            c.robot = r
            c.seed = s
            s += 1
            c.init()
            objs.append(r)
            robots.append(r)
            controllers.append(c)
    world.objects = objs
    world.robots = robots
    world.controllers = controllers
    world.ball = ball
    world.movers = [o for o in objs if o.has_dynamics]
    for o in objs:
        if hasattr(o, "bind"):
            o.bind(world)
    for o in objs:
        o.step(0, world)
    for c in controllers:
        c.configure()
    for c in controllers:
        c.trial_start()
    return Game(world, ball, robots, controllers)


def count_kicks(game: Game) -> None:
    """Wrap every robot's kick() so that game.kicks[id] counts the calls of the current step."""
    for r in game.robots:
        real = r.kick

        def kick(t, _real=real, _id=r.id):
            game.kicks[_id] = game.kicks.get(_id, 0) + 1
            _real(t)

        r.kick = kick  # type: ignore[method-assign]


def step(game: Game) -> None:
    """One kernel step: control systems in id order, then physics, then time advances."""
    world = game.world
    world.sim_time = game.steps * DT
    for c in game.controllers:
        c.step()
    for o in world.movers:
        o.step(DT, world)
    game.steps += 1


def commands(game: Game) -> dict[int, tuple[float, float, int]]:
    """Each robot's commanded heading and speed, and its kicks in the last step."""
    return {r.id: (r.desired_heading, r.desired_speed, game.kicks.get(r.id, 0)) for r in game.robots}


def play(west: str, east: str, seed: int = 3, math: str = "exact", steps: int = STEPS) -> Game:
    """A whole game (12 001 steps by default)."""
    game = new_game(west, east, seed, math)
    for _ in range(steps):
        step(game)
    return game

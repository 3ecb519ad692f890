"""Play stock-layout games of two stock teams through the real loader and kernel.

The scene is ``descriptions/robocup.dsc`` (the stock file) with its two team names replaced, so
ids and seeds are handed out as in stock-teams §10: field, four corner discs, the noisy ball
(id 5, seed = dsc seed + 5), West robot lines (ids 6–10), then East (11–15).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from tbsim import dsc
from tbsim.kernel import Kernel

ROBOCUP_DSC = Path(__file__).resolve().parents[2] / "descriptions" / "robocup.dsc"
STEPS = 12001
_TEAM = re.compile(r"(robot\s+EDU\.gatech\.cc\.is\.abstractrobot\.SocSmallSim\s+)(AIKHomoG|SchemaDemo)")


@dataclass
class Game:
    kernel: Kernel
    kicks: dict[int, int] = field(default_factory=dict)

    @property
    def ball(self):  # type: ignore[no-untyped-def]
        return self.kernel.world.ball

    @property
    def robots(self) -> list:
        return self.kernel.world.robots


def stock_scene(west: str, east: str) -> dsc.Scene:
    """robocup.dsc with ``west`` on the AIKHomoG lines and ``east`` on the SchemaDemo lines."""
    text = ROBOCUP_DSC.read_text(encoding="latin-1")
    text = _TEAM.sub(lambda m: m.group(1) + (west if m.group(2) == "AIKHomoG" else east), text)
    return dsc.parse_text(text, str(ROBOCUP_DSC))


def new_game(west: str, east: str, seed: int = 3, math: str = "exact") -> Game:
    """The stock world with the two teams, built and configured, ready for step 0."""
    kernel = Kernel(stock_scene(west, east), math=math, seed=seed)
    kernel.start_trial()
    return Game(kernel)


def count_kicks(game: Game) -> None:
    """Wrap every robot's kick() so that game.kicks[id] counts its calls (clear it per step)."""
    for r in game.robots:
        real = r.kick

        def kick(t, _real=real, _id=r.id):  # type: ignore[no-untyped-def]
            game.kicks[_id] = game.kicks.get(_id, 0) + 1
            _real(t)

        r.kick = kick  # type: ignore[method-assign]


def step(game: Game) -> None:
    """One kernel step: control systems in id order, then physics."""
    game.kernel.step()


def commands(game: Game) -> dict[int, tuple[float, float, int]]:
    """Each robot's commanded heading and speed, and its kicks since game.kicks was cleared."""
    return {r.id: (r.desired_heading, r.desired_speed, game.kicks.get(r.id, 0)) for r in game.robots}


def play(west: str, east: str, seed: int = 3, math: str = "exact") -> Game:
    """A whole game: the trial runs to the stock file's timeout (12 001 steps)."""
    game = new_game(west, east, seed, math)
    game.kernel.run_trial()
    return game

"""Behaviour of the stock teams in whole games, each team once on each side (fast math).

One module-level fixture plays five full games (every team West once and East once) through
the real kernel and records, at every step: each control system's status, each robot's command,
every kick together with whether the robot could kick, and the Kechze goalie's position.
"""

from __future__ import annotations

import math

import pytest

from gamekit import new_game
from tbsim.controllers.soccer.stock import STOCK_TEAMS
from tbsim.kernel.control import OK

#: Every stock team plays West once and East once.
PAIRINGS = (
    ("GoToBall", "BasicTeam"),
    ("BasicTeam", "SchemaDemo"),
    ("SchemaDemo", "AIKHomoG"),
    ("AIKHomoG", "Kechze"),
    ("Kechze", "GoToBall"),
)
GOAL_X = 1.37


class Recorder:
    def __init__(self, west: str, east: str) -> None:
        self.teams = {"W": west, "E": east}
        self.bad_status: list = []
        self.bad_command: list = []
        self.kicks: dict[str, int] = {"W": 0, "E": 0}
        self.kicks_without_ball: list = []
        self.goalie_offsets: list[tuple[float, float]] = []  # Kechze player 0: (|x − goal x|, y)


def _instrument(game, rec: Recorder) -> None:
    kernel = game.kernel
    for c in kernel.world.controllers:
        robot = c.robot
        side = "E" if robot.east else "W"
        real_step = c.step

        def step(_real=real_step, _robot=robot):
            status = _real()
            if status != OK:
                rec.bad_status.append((kernel.steps, _robot.id, status))
            return status

        c.step = step
        real_kick = robot.kick

        def kick(t, _real=real_kick, _robot=robot, _side=side):
            rec.kicks[_side] += 1
            if not _robot.can_kick(t):
                rec.kicks_without_ball.append((kernel.steps, _robot.id))
            _real(t)

        robot.kick = kick


def _check_step(kernel, rec: Recorder) -> None:
    for r in kernel.world.robots:
        h = r.desired_heading
        s = r.desired_speed
        if not (0.0 <= h <= 2 * math.pi) or not (0.0 <= s <= 1.0):
            rec.bad_command.append((kernel.steps, r.id, h, s))
        side = "E" if r.east else "W"
        if rec.teams[side] == "Kechze" and r.get_player_number(-1) == 0:
            rec.goalie_offsets.append((abs(r.x - (GOAL_X if r.east else -GOAL_X)), r.y))


@pytest.fixture(scope="module")
def games() -> list[tuple[Recorder, object]]:
    played = []
    for west, east in PAIRINGS:
        rec = Recorder(west, east)
        game = new_game(west, east, seed=3, math="fast")
        _instrument(game, rec)
        ended = game.kernel.run_trial(on_step=lambda k, rec=rec: _check_step(k, rec))
        assert ended and game.kernel.steps == 12001
        played.append((rec, game))
    return played


def test_every_team_plays_whole_games_on_both_sides_without_errors(games):
    sides = {(rec.teams["W"], "W") for rec, _ in games} | {(rec.teams["E"], "E") for rec, _ in games}
    # the first five stock teams (the later ones have their own whole-game tests)
    assert sides == {(t, s) for t in list(STOCK_TEAMS)[:5] for s in "WE"}
    for rec, game in games:
        assert rec.bad_status == [], rec.teams
        assert rec.bad_command == [], rec.teams
        report = game.ball.report()
        assert report["west"] + report["east"] == len(report["goals"])


def test_teams_kick_only_when_the_ball_is_in_the_kicker(games):
    for rec, _ in games:
        assert rec.kicks_without_ball == [], rec.teams
        for side, team in rec.teams.items():
            assert rec.kicks[side] > 0, (team, side)


def test_kechze_goalie_stays_in_front_of_its_goal(games):
    offsets = [o for rec, _ in games for o in rec.goalie_offsets]
    assert len(offsets) == 2 * 12001  # Kechze played once on each side
    assert max(dx for dx, _ in offsets) < 0.35
    assert max(abs(y) for _, y in offsets) < 0.45
    assert sum(dx for dx, _ in offsets) / len(offsets) < 0.1


def test_side_detection_from_the_goal_vectors():
    game = new_game("AIKHomoG", "Kechze", seed=3, math="fast")
    game.kernel.step()
    for c in game.kernel.world.controllers:
        east = c.robot.east
        if type(c).__name__ == "AIKHomoG":
            assert not east and (c.side, c.forward_angle) == (-1, 0.0)
        else:
            assert east and c.east is True


def test_games_are_deterministic():
    def positions():
        game = new_game("Kechze", "SchemaDemo", seed=5, math="fast")
        game.kernel.run_trial(max_steps=1500)
        ball = game.ball
        return [(r.x, r.y, r.st) for r in game.robots] + [(ball.x, ball.y)]

    assert positions() == positions()
